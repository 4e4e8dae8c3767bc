/// `kinsim validate-real` as a user runs it: bad frames get one clear line and exit 1; a real
/// Kinect frame gives result.json, result.md and plots, and an exit status that matches the
/// verdict.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/support/read_json.hpp"

namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("kinsim_validate_real_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Runs kinsim with `args`; returns the exit status, stdout+stderr in `output`.
int run(const std::string& args, const fs::path& log, std::string& output) {
  const std::string cmd = std::string(KINSIM_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  output = s.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void write_ascii_pcd(const fs::path& file, int width, int height, const std::string& point) {
  std::ofstream o(file);
  o << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " << width
    << "\nHEIGHT " << height << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << width * height
    << "\nDATA ascii\n";
  for (int i = 0; i < width * height; ++i) o << point << "\n";
}

TEST(ValidateReal, BadFramesGetOneLineAndExitOne) {
  const fs::path dir = temp_dir("bad");
  write_ascii_pcd(dir / "unorganized.pcd", 1000, 1, "0.1 0.2 1.5");
  write_ascii_pcd(dir / "all_nan.pcd", 320, 240, "nan nan nan");
  const struct {
    const char* file;
    const char* cause;
  } cases[] = {{"unorganized.pcd", "not organized"}, {"all_nan.pcd", "every point is NaN"}};
  for (const auto& c : cases) {
    std::string out;
    const fs::path frame = dir / c.file;
    EXPECT_EQ(run("validate-real " + frame.string() + " --out " + (dir / "out").string(),
                  dir / "log.txt", out),
              1)
        << out;
    EXPECT_NE(out.find(frame.string()), std::string::npos) << out;
    EXPECT_NE(out.find(c.cause), std::string::npos) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  }
  fs::remove_all(dir);
}

TEST(ValidateReal, RealKinectFrameEndToEnd) {
  const fs::path dir = temp_dir("frame");
  const std::string frame = KINSIM_SOURCE_DIR "/tests/data/kinect_grabber_332395.pcd";
  std::string out;
  const int status =
      run("validate-real " + frame + " --threads 2 --out " + dir.string(), dir / "log.txt", out);
  ASSERT_TRUE(status == 0 || status == 1) << out;
  const nlohmann::json r = kinsim::testing::read_json(dir / "result.json");
  EXPECT_EQ(r["passed"].get<bool>(), status == 0) << out;
  EXPECT_EQ(r["noise"]["model"], "kinect");
  ASSERT_EQ(r["frames"].size(), 1u);
  const nlohmann::json& bands = r["frames"][0]["bands"];
  ASSERT_GE(bands.size(), 3u);
  for (const nlohmann::json& b : bands) {
    // The real Kinect's error is spatially correlated and a few millimetres at these depths.
    EXPECT_GT(b["real"]["autocorrelation_rows"][0].get<double>(), 0.5);
    EXPECT_GT(b["real"]["sigma_m"].get<double>(), 0.0005);
    EXPECT_LT(b["real"]["sigma_m"].get<double>(), 0.05);
    EXPECT_EQ(b["real"]["autocorrelation_rows"].size(), 32u);
    EXPECT_GT(b["sim"]["count"].get<int>(), 0);
  }
  for (const char* f :
       {"result.md", "frame1_sigma.svg", "frame1_autocorrelation.svg", "frame1_normal_angle.svg"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_NE(out.find("row autocorrelation"), std::string::npos) << out;
  fs::remove_all(dir);
}

}  // namespace
