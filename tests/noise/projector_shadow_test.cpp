/// The projector shadow against the baseline geometry of a step edge.

#include <gtest/gtest.h>

#include "noise_test_scenes.hpp"

namespace kinsim {
namespace {

using namespace test;

NoiseConfig shadow_only() {
  NoiseConfig c = kinect();
  c.lateral.enabled = c.axial.enabled = c.quantization.enabled = c.dropout.enabled = false;
  return c;
}

struct Bands {
  std::vector<int> left, right;
};

/// Per row through the box: pixels with no return beside its left and right edges.
Bands bands(const Frame& f) {
  Bands b;
  const int W = f.width();
  for (int v = f.height() / 2 - f.height() / 6; v <= f.height() / 2 + f.height() / 6; ++v) {
    auto box = [&](int u) { return f.gt_depth[std::size_t(v) * W + u] < 1.25f; };
    auto dark = [&](int u) { return !valid(f.depth[std::size_t(v) * W + u]) && !box(u); };
    int first = 0;
    while (first < W && !box(first)) ++first;
    int last = W - 1;
    while (last >= 0 && !box(last)) --last;
    if (first >= W) continue;
    int l = 0, r = 0;
    while (first - 1 - l >= 0 && dark(first - 1 - l)) ++l;
    while (last + 1 + r < W && dark(last + 1 + r)) ++r;
    b.left.push_back(l), b.right.push_back(r);
  }
  return b;
}

TEST(ProjectorShadow, BandBesideTheLeftEdgeIsFbTimesTheInverseDepthStep) {
  for (const char* sensor : {"kinect-vga", "kinect-qvga"}) {
    SCOPED_TRACE(sensor);
    const Frame f = render(scene(kStepEdge, sensor), shadow_only());
    const double expected = f.sensor.fx * f.sensor.baseline * (1 / 1.0 - 1 / 1.5);  // 14.5, 7.25
    const Bands b = bands(f);
    ASSERT_GT(b.left.size(), 20u);
    for (std::size_t k = 0; k < b.left.size(); ++k) {
      EXPECT_LE(std::abs(b.left[k] - expected), 1.0) << "row " << k;
      EXPECT_EQ(b.right[k], 0) << "row " << k;  // the projector at +x sees the right side
    }
  }
}

TEST(ProjectorShadow, NoBaselineNoShadow) {
  const std::string yaml = "sensor: {preset: kinect-qvga, baseline: 0}\nnoise: kinect\n" +
                           std::string(kCamera) + "objects:\n" + kStepEdge;
  const Frame f = render(yaml, shadow_only());
  for (std::size_t i = 0; i < f.size(); ++i) ASSERT_EQ(valid(f.depth[i]), valid(f.gt_depth[i]));
}

TEST(ProjectorShadow, WiderBaselineWiderBand) {
  const std::string yaml = "sensor: {preset: kinect-vga, baseline: 0.15}\nnoise: kinect\n" +
                           std::string(kCamera) + "objects:\n" + kStepEdge;
  const Frame f = render(yaml, shadow_only());
  const Bands b = bands(f);
  ASSERT_FALSE(b.left.empty());
  for (int w : b.left) EXPECT_LE(std::abs(w - 29.0), 1.0);
}

TEST(ProjectorShadow, SurfacesFacingAwayFromTheProjectorAreDark) {
  // A fin 4 cm right of the camera, between it and the projector 7.5 cm to the right: the
  // camera sees one face, the projector the other.
  const std::string yaml = scene(
      "  - {name: fin, shape: {type: plane, size: [4, 2]}, pose: {position: [2, -0.04, 0], "
      "rotation_deg: [90, 0, 1]}}\n",
      "kinect-qvga");
  const Frame f = render(yaml, shadow_only());
  int seen = 0, lit = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    seen += valid(f.gt_depth[i]);
    lit += valid(f.depth[i]);
  }
  EXPECT_GT(seen, 100);
  EXPECT_EQ(lit, 0);
}

}  // namespace
}  // namespace kinsim
