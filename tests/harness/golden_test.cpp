/// `kinsim golden check|update` on the fast cases: the checked-in files agree, a changed number
/// or hash is reported with its key and both values and fails the run, update rewrites a file
/// so check agrees again, and bad requests fail with one line.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/support/kinsim_process.hpp"
#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

using kinsim::testing::run_kinsim;
using kinsim::testing::slurp;

class Golden : public kinsim::testing::ScratchDirTest {
 protected:
  /// A copy of the checked-in golden folder to alter.
  fs::path copy_golden() {
    const fs::path dir = dir_ / "golden";
    fs::copy(fs::path(KINSIM_SOURCE_DIR) / "golden", dir, fs::copy_options::recursive);
    return dir;
  }
  static nlohmann::json read(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }
  static void write(const fs::path& p, const nlohmann::json& j) {
    std::ofstream(p) << j.dump(2) << "\n";
  }
};

TEST_F(Golden, FastCasesAgreeWithTheCheckedInFiles) {
  const auto r =
      run_kinsim("golden check --fast --golden-dir " + std::string(KINSIM_SOURCE_DIR) + "/golden");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  for (const char* name : {"frame_hashes_qvga", "descriptors_bun0", "descriptors_frame"})
    EXPECT_NE(r.out.find(std::string("ok      ") + name), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("noise_validation"), std::string::npos) << "not a fast case";
}

TEST_F(Golden, EveryGoldenFileRecordsTheCommandThatMadeIt) {
  for (const auto& e : fs::directory_iterator(fs::path(KINSIM_SOURCE_DIR) / "golden")) {
    if (e.path().extension() != ".json") continue;
    const nlohmann::json j = read(e.path());
    ASSERT_TRUE(j.contains("golden")) << e.path();
    EXPECT_EQ(j["golden"]["command"].get<std::string>(),
              "kinsim golden update --case " + e.path().stem().string());
  }
}

TEST_F(Golden, ChangedSummaryNumberIsNamedWithBothValues) {
  const fs::path dir = copy_golden();
  nlohmann::json j = read(dir / "descriptors_bun0.json");
  const double mean = j["pfh"]["mean_bin"].get<double>();
  j["pfh"]["mean_bin"] = mean * 1.01;
  write(dir / "descriptors_bun0.json", j);
  const auto r = run_kinsim("golden check --case descriptors_bun0 --golden-dir " + dir.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("FAILED  descriptors_bun0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pfh.mean_bin: golden "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(", now "), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("1 of 1 cases FAILED"), std::string::npos) << r.err;
}

TEST_F(Golden, ChangedHashFailsExactlyAndUpdateRestoresIt) {
  const fs::path dir = copy_golden();
  const std::string original = slurp(dir / "descriptors_bun0.json");
  nlohmann::json j = read(dir / "descriptors_bun0.json");
  std::string sha = j["fpfh"]["sha256"].get<std::string>();
  sha[0] = sha[0] == '0' ? '1' : '0';
  j["fpfh"]["sha256"] = sha;
  write(dir / "descriptors_bun0.json", j);
  auto r = run_kinsim("golden check --case descriptors_bun0 --golden-dir " + dir.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("fpfh.sha256: golden"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("summary numbers agree"), std::string::npos) << r.out;

  r = run_kinsim("golden update --case descriptors_bun0 --golden-dir " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(dir / "descriptors_bun0.json"), original);
  r = run_kinsim("golden check --case descriptors_bun0 --golden-dir " + dir.string());
  EXPECT_EQ(r.code, 0) << r.out;
}

TEST_F(Golden, MissingFileFailsItsCase) {
  const fs::path dir = dir_ / "empty";
  fs::create_directories(dir);
  const auto r = run_kinsim("golden check --case descriptors_bun0 --golden-dir " + dir.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("descriptors_bun0.json missing"), std::string::npos) << r.out;
}

TEST_F(Golden, UnknownCaseFailsWithOneLine) {
  const auto r = run_kinsim("golden check --case no_such_case");
  EXPECT_NE(r.code, 0);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("no_such_case"), std::string::npos) << r.err;
}

}  // namespace
