/// Dropouts: range limits, grazing incidence, and the correlation window across depth jumps.

#include <gtest/gtest.h>

#include "noise_test_scenes.hpp"

namespace kinsim {
namespace {

using namespace test;

/// Only the dropout stage (and optionally the shadow), so every loss is its doing.
NoiseConfig dropouts_only(bool window, bool grazing) {
  NoiseConfig c = kinect();
  c.lateral.enabled = c.shadow.enabled = c.axial.enabled = c.quantization.enabled = false;
  if (!window) c.dropout.min_consistent = 0;
  if (!grazing) c.dropout.grazing_deg = 90;
  return c;
}

/// Of the pixels whose true depth is within [near, far].
double lost_fraction(const Frame& f, float near = 0, float far = 100) {
  int seen = 0, lost = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!valid(f.gt_depth[i]) || f.gt_depth[i] < near || f.gt_depth[i] > far) continue;
    ++seen;
    lost += !valid(f.depth[i]);
  }
  return seen ? double(lost) / seen : 0.0;
}

TEST(Dropouts, GrazingProbabilityRampsAroundTheLimit) {
  const Dropouts d(DropoutConfig{});  // 80 deg, ramp 5 deg
  const double deg = M_PI / 180;
  EXPECT_EQ(d.grazing_probability(60 * deg), 0.0);
  EXPECT_EQ(d.grazing_probability(75 * deg), 0.0);
  EXPECT_NEAR(d.grazing_probability(80 * deg), 0.5, 1e-12);
  EXPECT_EQ(d.grazing_probability(85 * deg), 1.0);
  DropoutConfig off;
  off.grazing_deg = 90;
  EXPECT_EQ(Dropouts(off).grazing_probability(89 * deg), 0.0);
}

TEST(Dropouts, GrazingPlanesLoseTheirReturnsSmoothPlanesDoNot) {
  // Around 1.5 m (the incidence there is close to the plane's angle; the image's edges see it
  // up to 29 deg steeper or flatter, and where it leaves the range the window meets a hole).
  const NoiseConfig c = dropouts_only(true, true);
  EXPECT_EQ(lost_fraction(render(scene(plane(1.5, 0)), c)), 0.0);
  EXPECT_EQ(lost_fraction(render(scene(plane(1.5, 60)), c), 1.4f, 1.6f), 0.0);
  // A steep but smooth slope passes the window test: only the grazing test removes pixels.
  EXPECT_EQ(lost_fraction(render(scene(plane(1.5, 78)), dropouts_only(true, false)), 1.4f, 1.6f),
            0.0);
  EXPECT_GT(lost_fraction(render(scene(plane(1.5, 78)), c), 1.4f, 1.6f), 0.3);
  // Near 90 deg nearly everything is lost; the ramp keeps a few.
  const Frame steep = render(scene(plane(1.5, 87)), dropouts_only(false, true));
  int centre_lost = 0, centre = 0;
  for (int v = 100; v < 140; ++v)
    for (int u = 150; u < 170; ++u) {
      const std::size_t i = std::size_t(v) * steep.width() + u;
      if (!valid(steep.gt_depth[i])) continue;
      ++centre, centre_lost += !valid(steep.depth[i]);
    }
  ASSERT_GT(centre, 0);
  EXPECT_EQ(centre_lost, centre);
}

TEST(Dropouts, RangeLimitsApplyToTheReportedDepth) {
  NoiseConfig c = dropouts_only(false, false);
  c.axial.enabled = true;
  c.axial.base = 0.05;  // 5 cm noise: the plane at 4.48 m straddles max_range 4.5 m
  const Frame f = render(scene(plane(4.48)), c);
  int beyond = 0, kept = 0;
  for (float z : f.depth)
    if (valid(z)) ++kept, beyond += z > 4.5f;
  EXPECT_EQ(beyond, 0);
  EXPECT_GT(kept, 1000);
  EXPECT_GT(lost_fraction(f), 0.2);
}

TEST(Dropouts, TheWindowFailsAcrossAStepOnBothSidesOnly) {
  // Without shadows, a pure depth jump: the window test removes a few pixels on each side of
  // the box's outline and nothing elsewhere.
  const Frame f = render(scene(kStepEdge, "kinect-vga"), dropouts_only(true, false));
  const int W = f.width();
  const int v = f.height() / 2;
  int first = 0;
  while (f.gt_depth[std::size_t(v) * W + first] > 1.25f) ++first;
  int lost_near = 0, lost_far = 0;
  for (int u = 0; u < W; ++u) {
    const bool lost = !valid(f.depth[std::size_t(v) * W + u]);
    (std::abs(u - first) <= 4 ? lost_near : lost_far) += lost;
  }
  EXPECT_GE(lost_near, 2);  // a 9x9 window straddling the edge
  EXPECT_LE(lost_near, 8);
  EXPECT_LE(lost_far, 8);  // the right edge, no more
  // With fewer pixels required consistent, fewer are lost.
  NoiseConfig lenient = dropouts_only(true, false);
  lenient.dropout.min_consistent = 0.5;
  EXPECT_LT(lost_fraction(render(scene(kStepEdge, "kinect-vga"), lenient)), lost_fraction(f));
}

TEST(Dropouts, CreasesAreNotJumps) {
  // A box seen across its vertical edge: two faces meet at a crease, depth is continuous.
  const Frame f = render(
      scene("  - {name: box, shape: {type: box, size: [1, 1, 1]}, pose: {position: [2.2, 0, 0], "
            "rotation_deg: [0, 0, 45]}}\n"),
      dropouts_only(true, false));
  const int W = f.width(), v = f.height() / 2;
  for (int u = W / 2 - 20; u <= W / 2 + 20; ++u)
    EXPECT_TRUE(valid(f.depth[std::size_t(v) * W + u])) << u;
}

}  // namespace
}  // namespace kinsim
