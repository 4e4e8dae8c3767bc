/// Noisy frames depend on the scene, the seed and the frame index only: never on the thread
/// count or the order frames are rendered in.

#include <gtest/gtest.h>

#include "noise_test_scenes.hpp"

namespace kinsim {
namespace {

using namespace test;

void expect_identical(const Frame& a, const Frame& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(same_bytes(a.depth.data(), b.depth.data(), a.size() * sizeof(float)));
  EXPECT_TRUE(same_bytes(a.points.data(), b.points.data(), a.size() * sizeof(Eigen::Vector3f)));
  EXPECT_TRUE(same_bytes(a.normals.data(), b.normals.data(), a.size() * sizeof(Eigen::Vector3f)));
  EXPECT_TRUE(same_bytes(a.gt_depth.data(), b.gt_depth.data(), a.size() * sizeof(float)));
}

TEST(NoiseDeterminism, ByteIdenticalForOneAndTwoThreads) {
  for (const char* sensor : {"kinect-qvga", "kinect-vga"}) {
    const std::string yaml = scene(kClutter, sensor);
    const Frame two = render(yaml, 0, RenderOptions{2});
    const Frame one = render(yaml, 0, RenderOptions{1});
    SCOPED_TRACE(sensor);
    expect_identical(one, two);
  }
}

TEST(NoiseDeterminism, RecastJitterIsByteIdenticalToo) {
  NoiseConfig c = kinect();
  c.lateral.method = LateralJitterConfig::Method::kRecast;
  const std::string yaml = scene(kClutter);
  expect_identical(render(yaml, c, 0, RenderOptions{1}), render(yaml, c, 0, RenderOptions{2}));
}

TEST(NoiseDeterminism, FramesInAnyOrderAndSeedsDiffer) {
  std::string yaml = scene(kClutter);
  SceneSpec spec = parse_scene(yaml, "test.yaml", ".");
  spec.frames = 3;
  SequenceRenderer forward(spec), backward(spec);
  const Frame f2 = forward.render(2), b2 = backward.render(2);
  forward.render(0), forward.render(1);
  expect_identical(f2, b2);
  expect_identical(forward.render(2), b2);
  // Another frame index or another seed draws other noise.
  const Frame f1 = forward.render(1);
  EXPECT_FALSE(same_bytes(f1.depth.data(), f2.depth.data(), f1.size() * sizeof(float)));
  spec.seed = 4;
  const Frame other_seed = SequenceRenderer(spec).render(2);
  EXPECT_FALSE(same_bytes(other_seed.depth.data(), f2.depth.data(), f2.size() * sizeof(float)));
}

}  // namespace
}  // namespace kinsim
