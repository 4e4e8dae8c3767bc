/// `kinsim motion` as scripts use it: two frames written by `kinsim render` in, a mask, regions
/// and moving points out; one-line errors and nothing written for bad input.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/io/pcd_cloud.hpp"
#include "tests/support/kinsim_process.hpp"

namespace {

using kinsim::testing::KinsimRun;

class MotionCli : public kinsim::testing::ScratchDirTest {
 protected:
  KinsimRun run(const std::string& sub, const std::string& args) {
    return kinsim::testing::run_kinsim(sub + " " + args);
  }

  /// Frames 0 and 1 of the default scene (noise on): the ball has rolled 3.3 cm.
  void render_two_frames() {
    const KinsimRun r = run("render", "--frames 2 --no-preview --out " + (dir_ / "seq").string());
    ASSERT_EQ(r.code, 0) << r.err;
  }
  std::string frame(int i) const {
    return (dir_ / "seq" / "cloud" / (i == 0 ? "000000.pcd" : "000001.pcd")).string();
  }
  std::string out() const { return (dir_ / "motion").string(); }

  void expect_failure(const std::string& args, const std::string& part) {
    kinsim::testing::expect_one_line_error(run("motion", args), args, part);
    EXPECT_FALSE(std::filesystem::exists(out())) << args;
  }
};

TEST_F(MotionCli, DetectsTheRollingBall) {
  render_two_frames();
  const KinsimRun r = run("motion", frame(0) + " " + frame(1) + " --out " + out() + " --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"mask.png", "regions.json", "moving.pcd", "preview.png"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / "motion" / f)) << f;

  std::ifstream in(dir_ / "motion" / "regions.json");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str());
  EXPECT_EQ(j["width"], 640);
  EXPECT_EQ(j["height"], 480);
  ASSERT_GE(j["regions"].size(), 1u);
  // The largest region is the ball: about 100 px across near the bottom middle of the image,
  // its moving points at ~1.7 m.
  const nlohmann::json* ball = &j["regions"][0];
  for (const nlohmann::json& g : j["regions"])
    if (g["pixels"].get<int>() > (*ball)["pixels"].get<int>()) ball = &g;
  EXPECT_GT((*ball)["pixels"].get<int>(), 3000);
  EXPECT_GT((*ball)["bbox"]["v_min"].get<int>(), 330);
  EXPECT_NEAR((*ball)["centroid"][2].get<double>(), 1.7, 0.2);

  const kinsim::core::PcdCloud moving = kinsim::core::read_pcd(out() + "/moving.pcd");
  EXPECT_EQ(moving.height, 1);
  EXPECT_EQ(std::size_t(moving.width), j["moving_points"].get<std::size_t>());
  EXPECT_GT(moving.width, 2000);

  // The same frames in the other order: the ball's old and new places swap flags, not pixels.
  const std::string back = (dir_ / "back").string();
  ASSERT_EQ(run("motion", frame(1) + " " + frame(0) + " --out " + back).code, 0);
  std::ifstream in2(back + "/regions.json");
  std::stringstream text2;
  text2 << in2.rdbuf();
  const nlohmann::json k = nlohmann::json::parse(text2.str());
  EXPECT_NEAR(k["moving_pixels"].get<double>(), j["moving_pixels"].get<double>(),
              0.05 * j["moving_pixels"].get<double>());
}

TEST_F(MotionCli, SameFilesForAnyThreadCount) {
  render_two_frames();
  ASSERT_EQ(run("motion", frame(0) + " " + frame(1) + " --out " + out() + " --threads 1").code, 0);
  const std::string two = (dir_ / "two").string();
  ASSERT_EQ(run("motion", frame(0) + " " + frame(1) + " --out " + two + " --threads 2").code, 0);
  for (const char* f : {"mask.png", "regions.json", "moving.pcd", "preview.png"})
    EXPECT_EQ(kinsim::testing::slurp(dir_ / "motion" / f), kinsim::testing::slurp(two + "/" + f))
        << f;
}

TEST_F(MotionCli, RejectsBadInput) {
  render_two_frames();
  const std::string data = KINSIM_TEST_DATA_DIR;
  expect_failure((dir_ / "missing.pcd").string() + " " + frame(1) + " --out " + out(),
                 "missing.pcd");
  expect_failure(frame(0) + " " + (dir_ / "gone.pcd").string() + " --out " + out(), "gone.pcd");
  expect_failure(data + "/bun0.pcd " + frame(1) + " --out " + out(), "not organized");
  // office1.pcd is a real 640x480 Kinect frame; a QVGA render does not match it.
  const KinsimRun q = run(
      "render", "--frames 1 --no-preview --sensor kinect-qvga --out " + (dir_ / "qvga").string());
  ASSERT_EQ(q.code, 0) << q.err;
  expect_failure(
      (dir_ / "qvga" / "cloud" / "000000.pcd").string() + " " + frame(1) + " --out " + out(),
      "does not match");
  std::ofstream(dir_ / "junk.pcd") << "not a pcd\n";
  expect_failure((dir_ / "junk.pcd").string() + " " + frame(1) + " --out " + out(), "junk.pcd");
  expect_failure(frame(0) + " " + frame(1) + " --out " + out() + " --angle 0", "--angle");
  expect_failure(frame(0) + " " + frame(1) + " --out " + out() + " --normals slow", "--normals");
}

TEST_F(MotionCli, UsesNormalsFromTheFile) {
  render_two_frames();
  // kinsim normals writes PointNormal files; motion then takes their normals and curvature.
  for (int i = 0; i < 2; ++i) {
    const std::string n = (dir_ / ("n" + std::to_string(i) + ".pcd")).string();
    ASSERT_EQ(run("normals", frame(i) + " " + n + " --radius 0.03 --method fast").code, 0);
  }
  const KinsimRun r = run(
      "motion", (dir_ / "n0.pcd").string() + " " + (dir_ / "n1.pcd").string() + " --out " + out());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(dir_ / "motion" / "regions.json");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str());
  EXPECT_EQ(j["options"]["normals"]["method"], "from the input files");
  EXPECT_GT(j["moving_pixels"].get<int>(), 3000);
}

}  // namespace
