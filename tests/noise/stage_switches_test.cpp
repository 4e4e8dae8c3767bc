/// Every stage switches off alone, and then leaves what the other stages do unchanged: each
/// stage draws from its own random stream and reads only the geometry it needs.

#include <gtest/gtest.h>

#include "noise_test_scenes.hpp"

namespace kinsim {
namespace {

using namespace test;

std::vector<std::uint8_t> returns(const Frame& f) {
  std::vector<std::uint8_t> m(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) m[i] = valid(f.depth[i]);
  return m;
}

int count(const std::vector<std::uint8_t>& m) {
  int n = 0;
  for (auto x : m) n += x;
  return n;
}

class StageSwitches : public ::testing::Test {
 protected:
  std::string yaml = scene(kClutter);
  Frame all = render(yaml, kinect());
};

TEST_F(StageSwitches, EverythingOffIsTheIdealSensor) {
  NoiseConfig c = kinect();
  c.lateral.enabled = c.shadow.enabled = c.axial.enabled = c.quantization.enabled =
      c.dropout.enabled = false;
  const Frame f = render(yaml, c);
  const Frame ideal = render(scene(kClutter, "kinect-qvga", "none"));
  EXPECT_TRUE(same_bytes(f.depth.data(), ideal.depth.data(), f.size() * sizeof(float)));
  EXPECT_TRUE(same_bytes(f.gt_depth.data(), ideal.gt_depth.data(), f.size() * sizeof(float)));
}

TEST_F(StageSwitches, AxialOffKeepsEveryDropoutAndShadow) {
  NoiseConfig c = kinect();
  c.axial.enabled = false;
  const Frame f = render(yaml, c);
  EXPECT_EQ(returns(f), returns(all));
  // Without axial noise, the quantized depth stays on the lattice of the jittered geometry.
  int changed = 0;
  for (std::size_t i = 0; i < f.size(); ++i)
    changed += valid(f.depth[i]) && f.depth[i] != all.depth[i];
  EXPECT_GT(changed, count(returns(f)) / 10);
}

TEST_F(StageSwitches, QuantizationOffKeepsTheMaskAndTheNoiseBeforeIt) {
  NoiseConfig c = kinect();
  c.quantization.enabled = false;
  const Frame f = render(yaml, c);
  EXPECT_EQ(returns(f), returns(all));
  // Quantizing the unquantized output gives the full model's depth exactly.
  const DisparityQuantizer q(c.quantization);
  const double fb = MatchingScale::of(f.sensor, c.matching_width).fb;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (valid(f.depth[i])) {
      ASSERT_EQ(q.quantize(f.depth[i], fb), all.depth[i]) << i;
    }
}

TEST_F(StageSwitches, ShadowOffKeepsTheDepthOfLitPixels) {
  NoiseConfig c = kinect();
  c.shadow.enabled = false;
  const Frame f = render(yaml, c);
  int lit = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!valid(all.depth[i])) continue;
    ++lit;
    ASSERT_TRUE(valid(f.depth[i])) << i;  // shadows only ever remove returns
    ASSERT_EQ(f.depth[i], all.depth[i]) << i;
  }
  EXPECT_GT(count(returns(f)), lit + 100);  // the scene has shadows to lose
}

TEST_F(StageSwitches, DropoutsOffLeavesOnlyShadowsAndHoles) {
  NoiseConfig c = kinect();
  c.dropout.enabled = false;
  const Frame f = render(yaml, c);
  NoiseConfig only_shadow = kinect();
  only_shadow.axial.enabled = only_shadow.quantization.enabled = only_shadow.dropout.enabled =
      false;
  EXPECT_EQ(returns(f), returns(render(yaml, only_shadow)));
  for (std::size_t i = 0; i < f.size(); ++i)
    if (valid(all.depth[i])) {
      ASSERT_EQ(f.depth[i], all.depth[i]) << i;
    }
  EXPECT_GT(count(returns(f)), count(returns(all)));
}

TEST_F(StageSwitches, LateralOffSamplesEachPixelsOwnRay) {
  NoiseConfig c = kinect();
  c.lateral.enabled = c.axial.enabled = c.quantization.enabled = c.dropout.enabled = false;
  const Frame f = render(yaml, c);
  for (std::size_t i = 0; i < f.size(); ++i)
    if (valid(f.depth[i])) {
      ASSERT_EQ(f.depth[i], f.gt_depth[i]) << i;
    }
}

TEST_F(StageSwitches, PointsFollowTheFinalDepthOnEachPixelsOwnRay) {
  const Frame ideal = render(scene(kClutter, "kinect-qvga", "none"));
  const SensorModel& s = all.sensor;
  for (int v = 0; v < s.height; ++v)
    for (int u = 0; u < s.width; ++u) {
      const std::size_t i = std::size_t(v) * s.width + u;
      ASSERT_EQ(all.class_id[i], ideal.class_id[i]);
      ASSERT_EQ(all.instance_id[i], ideal.instance_id[i]);
      ASSERT_TRUE(same_bytes(&all.gt_depth[i], &ideal.gt_depth[i], sizeof(float)));
      if (!valid(all.depth[i])) {
        ASSERT_FALSE(all.points[i].allFinite());
        ASSERT_FALSE(all.normals[i].allFinite());
        continue;
      }
      const Eigen::Vector3f expected = s.ray(float(u), float(v)) * all.depth[i];
      ASSERT_LT((all.points[i] - expected).norm(), 1e-6f * all.depth[i]) << u << "," << v;
      ASSERT_NEAR(all.normals[i].norm(), 1.0f, 1e-5f);
    }
}

}  // namespace
}  // namespace kinsim
