/// `kinsim validate-noise` runs, meets every criterion, writes its report, and agrees with the
/// checked-in golden figures.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/support/read_json.hpp"

namespace fs = std::filesystem;

namespace {

using kinsim::testing::read_json;

TEST(ValidateNoise, EveryCriterionMetAndTheGoldenFiguresReproduced) {
  const fs::path dir =
      fs::temp_directory_path() / ("kinsim_validate_noise_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string cmd = std::string(KINSIM_BINARY) + " validate-noise --out " + dir.string() +
                          " > " + (dir.string() + ".log") + " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "see " << dir.string() << ".log";
  for (const char* f : {"report.json", "report.md", "sigma_z.svg", "level_spacing.svg",
                        "incidence.svg", "dropouts.svg", "shadow_band.svg", "step_edge.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const nlohmann::json report = read_json(dir / "report.json");
  EXPECT_TRUE(report["all_criteria_met"].get<bool>());
  EXPECT_EQ(report["criteria_passed"], report["criteria_total"]);
  EXPECT_GE(report["criteria_total"].get<int>(), 40);

  // The measured figures match golden/noise_validation.json: the same seed renders the same
  // frames; the tolerance only absorbs float differences between machines.
  const nlohmann::json golden =
      read_json(fs::path(KINSIM_SOURCE_DIR) / "golden" / "noise_validation.json");
  ASSERT_EQ(golden["criteria"].size(), report["criteria"].size());
  for (std::size_t k = 0; k < golden["criteria"].size(); ++k) {
    const auto& g = golden["criteria"][k];
    const auto& r = report["criteria"][k];
    EXPECT_EQ(g["name"], r["name"]);
    const double gm = g["measured"].get<double>(), rm = r["measured"].get<double>();
    EXPECT_NEAR(rm, gm, 0.01 * std::abs(gm) + 1e-9) << g["name"];
  }
  fs::remove_all(dir);
  fs::remove(dir.string() + ".log");
}

}  // namespace
