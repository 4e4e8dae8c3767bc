/// Lateral noise: each pixel samples the scene a sub-pixel Gaussian distance from its ray.

#include <gtest/gtest.h>

#include "noise_test_scenes.hpp"

namespace kinsim {
namespace {

using namespace test;

NoiseConfig lateral_only(LateralJitterConfig::Method method) {
  NoiseConfig c = kinect();
  c.shadow.enabled = c.axial.enabled = c.quantization.enabled = c.dropout.enabled = false;
  c.lateral.method = method;
  return c;
}

TEST(LateralJitter, SigmaIsInMatchingPixels) {
  const LateralJitter j(LateralJitterConfig{}, 640);
  EXPECT_DOUBLE_EQ(j.sigma_px(640), 0.5);
  EXPECT_DOUBLE_EQ(j.sigma_px(320), 0.25);  // QVGA pixels are two VGA pixels wide
}

/// On a tilted plane the jittered depth moves along the slope: sigma_depth = |dz/du| sigma_px.
TEST(LateralJitter, ResampleAndRecastAgreeWithTheSlope) {
  const std::string yaml = scene(plane(1.5, 60), "kinect-vga");
  for (auto method :
       {LateralJitterConfig::Method::kResample, LateralJitterConfig::Method::kRecast}) {
    SCOPED_TRACE(lateral_method_name(method));
    const Frame f = render(yaml, lateral_only(method));
    const int W = f.width();
    double sum2 = 0, expected2 = 0;
    int n = 0;
    for (int v = 200; v < 280; ++v)
      for (int u = 280; u < 360; ++u) {
        const std::size_t i = std::size_t(v) * W + u;
        if (!valid(f.depth[i])) continue;
        const double r = double(f.depth[i]) - f.gt_depth[i];
        const double du = 0.5 * (f.gt_depth[i + 1] - f.gt_depth[i - 1]);
        const double dv = 0.5 * (f.gt_depth[i + W] - f.gt_depth[i - W]);
        sum2 += r * r, expected2 += (du * du + dv * dv) * 0.25, ++n;
      }
    ASSERT_GT(n, 6000);
    EXPECT_NEAR(std::sqrt(sum2 / n), std::sqrt(expected2 / n), 0.03 * std::sqrt(expected2 / n));
  }
}

/// Both methods draw the same jitter; on a plane the tangent-plane resample is exact.
TEST(LateralJitter, ResampleEqualsRecastOnAPlane) {
  const std::string yaml = scene(plane(1.5, 70), "kinect-vga");
  const Frame a = render(yaml, lateral_only(LateralJitterConfig::Method::kResample));
  const Frame b = render(yaml, lateral_only(LateralJitterConfig::Method::kRecast));
  int compared = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!valid(a.depth[i]) || !valid(b.depth[i])) continue;
    ASSERT_NEAR(a.depth[i], b.depth[i], 2e-5f * a.depth[i]) << i;
    ++compared;
  }
  EXPECT_GT(compared, 50000);
}

TEST(LateralJitter, FrontalPlanesAreUnchangedAndEdgesGetRagged) {
  const Frame flat =
      render(scene(plane(2.0), "kinect-vga"), lateral_only(LateralJitterConfig::Method::kResample));
  for (std::size_t i = 0; i < flat.size(); ++i)
    if (valid(flat.depth[i])) {
      ASSERT_NEAR(flat.depth[i], flat.gt_depth[i], 1e-5f);
    }
  const Frame edge =
      render(scene(kStepEdge, "kinect-vga"), lateral_only(LateralJitterConfig::Method::kResample));
  int swapped = 0;
  for (std::size_t i = 0; i < edge.size(); ++i)
    if (valid(edge.depth[i]) && std::abs(edge.depth[i] - edge.gt_depth[i]) > 0.25f) ++swapped;
  EXPECT_GT(swapped, 100);  // pixels beside the box's outline now see the other surface
}

}  // namespace
}  // namespace kinsim
