/// `kinsim validate-motion` meets the precision and recall on the default sequence and
/// reproduces golden/motion_detection.json.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/support/read_json.hpp"

namespace fs = std::filesystem;

namespace {

using kinsim::testing::read_json;

TEST(ValidateMotion, TargetsMetAndTheGoldenFiguresReproduced) {
  const fs::path dir =
      fs::temp_directory_path() / ("kinsim_validate_motion_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // The default scene with its own noise, the structured-light sensor (the golden case runs
  // the same).
  const std::string cmd = std::string(KINSIM_BINARY) + " validate-motion --threads 2 --out " +
                          dir.string() + " > " + dir.string() + ".log 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "see " << dir.string() << ".log";
  const nlohmann::json r = read_json(dir / "report.json");
  EXPECT_TRUE(r["all_criteria_met"].get<bool>());
  EXPECT_GE(r["precision"].get<double>(), 0.95);
  EXPECT_GE(r["recall"].get<double>(), 0.90);
  EXPECT_EQ(r["pairs"].size(), 29u);
  // The worst pair is one of the pairs, and no better than the whole sequence.
  const nlohmann::json& worst = r["worst_pair"];
  EXPECT_LE(worst["precision"]["value"].get<double>(), r["precision"].get<double>());
  EXPECT_LE(worst["recall"]["value"].get<double>(), r["recall"].get<double>());
  const nlohmann::json& pair = r["pairs"][worst["recall"]["frame"].get<int>() - 1];
  EXPECT_DOUBLE_EQ(worst["recall"]["value"].get<double>(),
                   pair["true_positive"].get<double>() / pair["observable"].get<double>());

  // Same seed, same frames: the counts match the golden file; 1% absorbs float differences
  // between CPUs and Embree code paths.
  const nlohmann::json g =
      read_json(fs::path(KINSIM_SOURCE_DIR) / "golden" / "motion_detection.json");
  EXPECT_EQ(g["options"], r["options"]);
  EXPECT_NEAR(r["precision"].get<double>(), g["precision"].get<double>(), 0.01);
  EXPECT_NEAR(r["recall"].get<double>(), g["recall"].get<double>(), 0.01);
  for (const char* k : {"ground_truth", "observable", "detected", "true_positive"}) {
    const double gv = g["total"][k].get<double>(), rv = r["total"][k].get<double>();
    EXPECT_NEAR(rv, gv, 0.01 * gv) << k;
  }
  fs::remove_all(dir);
  fs::remove(dir.string() + ".log");
}

}  // namespace
