/// The rosbag layout without ROS: the REP-103 rotation between a camera's body and optical frames,
/// the object names a tf tree can take, and the bag as a file (atomic, listed with its SHA-256,
/// the same bytes for any thread count). tests/python/test_rosbag.py reads the bag's messages
/// back with Debian's python3-rosbag.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "render/io/sha256.hpp"
#include "render/sequence/openni_frames.hpp"
#include "render/sequence/rosbag_layout.hpp"
#include "render/sequence/sequence_renderer.hpp"
#include "render/sequence/sequence_writer.hpp"
#include "tests/support/read_json.hpp"
#include "tests/support/scratch_dir.hpp"

namespace kinsim {
namespace {

namespace fs = std::filesystem;
using testing::read_json;
using testing::slurp;

// Small and fast: QVGA, three frames, a moving ball before a wall, a camera that turns (so the
// bag's poses differ per frame), the structured-light noise (so the thread count could matter,
// and must not).
const char* kScene = R"(
sensor: kinect-qvga
fps: 15
frames: 3
seed: 3
noise: kinect
camera:
  trajectory:
    - {t: 0.0, position: [0, 0, 1], look_at: [3, 0, 1]}
    - {t: 1.0, position: [0, 0.2, 1], look_at: [3, 0.5, 0.8]}
objects:
  - {name: wall, shape: {type: plane, size: [6, 6]}, pose: {position: [3, 0, 1], rotation_deg: [0, 90, 0]}}
  - name: ball
    shape: {type: sphere, radius: 0.2}
    trajectory:
      - {t: 0.0, position: [2, -0.3, 1]}
      - {t: 1.0, position: [2, 0.3, 1]}
)";

TEST(OpenniFrames, OpticalAxesInTheCameraBody) {
  const Eigen::Matrix3d r = openni::link_from_optical().linear();
  // REP-103: the body looks along x with y left and z up; the optical frame along z, x right,
  // y down.
  EXPECT_TRUE((r * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE((r * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE((r * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  // openni_launch's static transform: yaw -pi/2, pitch 0, roll -pi/2.
  const double h = M_PI / 2;
  const Eigen::Matrix3d openni = (Eigen::AngleAxisd(-h, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(-h, Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
  EXPECT_TRUE(r.isApprox(openni, 1e-12));
}

TEST(OpenniFrames, BodyPoseComposesBackToTheOpticalPose) {
  Eigen::Isometry3d world_from_optical = Eigen::Isometry3d::Identity();
  world_from_optical.linear() =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  world_from_optical.translation() = Eigen::Vector3d(0.5, -1, 1.2);
  const Eigen::Isometry3d body = openni::world_from_link(world_from_optical);
  EXPECT_TRUE((body * openni::link_from_optical()).isApprox(world_from_optical, 1e-12));
  // The default camera looks along world +x, level: its body axes are the world's.
  SequenceRenderer level(parse_scene(kScene, "level.yaml", "."));
  const Eigen::Isometry3d start = openni::world_from_link(level.render(0).world_from_camera);
  EXPECT_TRUE(start.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-9));
}

TEST(OpenniFrames, ObjectNamesThatCannotBeTfFrames) {
  EXPECT_EQ(tf_frame_problem("ball"), "");
  EXPECT_EQ(tf_frame_problem("shelf_2/book"), "");
  for (const char* bad :
       {"", "world", "camera_link", "camera_rgb_optical_frame", "/ball", "two words", "tab\tname"})
    EXPECT_NE(tf_frame_problem(bad), "") << "'" << bad << "'";
}

class RosbagLayoutTest : public testing::ScratchDirTest {
 protected:
  /// Renders kScene (objects as given) into dir_/name in the rosbag layout.
  fs::path render(const std::string& name, int threads, const char* scene = kScene) {
    SequenceRenderer renderer(parse_scene(scene, "bag.yaml", "."), RenderOptions{threads});
    OutputOptions options;
    options.layout = OutputLayout::kRosbag;
    options.threads = threads;
    const fs::path out = dir_ / name;
    SequenceWriter writer(out, renderer.spec(), renderer.world(), options, "test");
    for (int i = 0; i < renderer.spec().frames; ++i) writer.write(renderer.render(i));
    writer.finish();
    return out;
  }
};

TEST_F(RosbagLayoutTest, OneBagListedWithItsHashAndTheSameBytesForAnyThreadCount) {
  const fs::path one = render("one", 1), two = render("two", 2);
  const std::string bag = slurp(one / RosbagLayout::kFile);
  EXPECT_EQ(bag.rfind("#ROSBAG V2.0\n", 0), 0u);
  EXPECT_EQ(bag, slurp(two / RosbagLayout::kFile));
  // The bag and the manifest, nothing else; no temporary left behind.
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(one)) {
    ++entries;
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
  EXPECT_EQ(entries, 2u);
  const nlohmann::json m = read_json(one / "manifest.json");
  EXPECT_EQ(m["layout"], "rosbag");
  ASSERT_EQ(m["files"].size(), 1u);
  EXPECT_EQ(m["files"][0]["path"], RosbagLayout::kFile);
  EXPECT_EQ(m["files"][0]["sha256"], sha256_file(one / RosbagLayout::kFile));
  EXPECT_EQ(m["rosbag"]["topics"].size(), 9u);
  EXPECT_EQ(m["frames"].size(), 3u);
}

TEST_F(RosbagLayoutTest, AnObjectNamedAfterACameraFrameFailsBeforeAnyFileIsWritten) {
  std::string scene = kScene;
  scene.replace(scene.find("name: ball"), 10, "name: camera_link");
  try {
    render("bad", 1, scene.c_str());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("object 'camera_link'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

TEST_F(RosbagLayoutTest, ASequenceThatStopsEarlyLeavesNoBag) {
  SequenceRenderer renderer(parse_scene(kScene, "bag.yaml", "."), RenderOptions{1});
  OutputOptions options;
  options.layout = OutputLayout::kRosbag;
  {
    SequenceWriter writer(dir_, renderer.spec(), renderer.world(), options, "test");
    writer.write(renderer.render(0));
  }  // destroyed without finish(), as when a later frame throws
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace kinsim
