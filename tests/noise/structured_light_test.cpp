/// The structured-light sensor (`noise: kinect`) on targets with closed-form geometry: the dot
/// pattern and the matcher recover a plane's depth within the disparity lattice, neighbouring
/// pixels share their error over the correlation window, dark surfaces return nothing, and the
/// shadow beside a step edge keeps its baseline width.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>

#include "noise_test_scenes.hpp"

namespace kinsim {
namespace {

using namespace test;

/// The sensor without IR noise or device distortion: what is left is the matcher itself.
NoiseConfig noiseless() {
  NoiseConfig c = structured_light();
  c.ir.read_noise = c.ir.shot_noise = c.ir.speckle_contrast = 0;
  c.distortion.enabled = false;
  return c;
}

/// Level step z^2 / (8 f b) of the 640 px matching image.
double level_step(double z) {
  return z * z / (8 * 580.0 * 0.075);
}

struct PlaneError {
  double valid_fraction = 0, within_one_level = 0, within_two_levels = 0;
  double max_error = 0, mean_error = 0;
};

/// Depth error on the central half of the image (no border windows), in level steps.
PlaneError plane_error(const Frame& f, double z) {
  PlaneError e;
  int n = 0, total = 0;
  for (int v = f.height() / 4; v < 3 * f.height() / 4; ++v)
    for (int u = f.width() / 4; u < 3 * f.width() / 4; ++u) {
      const std::size_t i = std::size_t(v) * std::size_t(f.width()) + std::size_t(u);
      ++total;
      if (!valid(f.depth[i])) continue;
      const double err = (f.depth[i] - f.gt_depth[i]) / level_step(z);
      e.max_error = std::max(e.max_error, std::abs(err));
      e.within_one_level += std::abs(err) <= 1.0 + 0.0005 / level_step(z);
      e.within_two_levels += std::abs(err) <= 2.0 + 0.0005 / level_step(z);
      e.mean_error += err;
      ++n;
    }
  e.valid_fraction = double(n) / total;
  e.within_one_level /= std::max(1, n);
  e.within_two_levels /= std::max(1, n);
  e.mean_error /= std::max(1, n);
  return e;
}

TEST(StructuredLight, NoiselessPlaneIsMatchedWithinTheDisparityLattice) {
  for (double z : {0.8, 1.5, 2.5}) {
    SCOPED_TRACE(z);
    const Frame f = render(scene(plane(z), "kinect-vga"), noiseless());
    const PlaneError e = plane_error(f, z);
    EXPECT_GT(e.valid_fraction, 0.99);
    // Nearly every pixel on the plane's own level or the next one (the 1/8 px lattice plus
    // the 1 mm rounding), nearly all within two (the sub-pixel fit's residual bias); rare
    // windows whose dots fall badly miss by a few levels.
    EXPECT_GT(e.within_one_level, 0.97);
    EXPECT_GT(e.within_two_levels, 0.995);
    EXPECT_LT(e.max_error, 5.0);
    EXPECT_LT(std::abs(e.mean_error), 0.1);
  }
}

TEST(StructuredLight, DepthLevelsKeepTheirLatticeSpacingAtBothResolutions) {
  // A plane tilted 60 deg spans a range of depths around 1.5 m: its distinct reported depths
  // are the 1/8 px disparity levels, z^2 / (8 f b) apart, at VGA and (matched at 640) at QVGA.
  for (const char* sensor : {"kinect-vga", "kinect-qvga"}) {
    SCOPED_TRACE(sensor);
    const Frame f = render(scene(plane(1.5, 60), sensor), structured_light());
    std::map<float, int> levels;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (valid(f.depth[i]) && std::abs(f.depth[i] - 1.5f) < 0.05f) ++levels[f.depth[i]];
    std::vector<double> gaps;
    float previous = -1;
    for (const auto& [z, count] : levels) {
      if (count < 20) continue;
      if (previous > 0) gaps.push_back(z - previous);
      previous = z;
    }
    ASSERT_GT(gaps.size(), 5u);
    std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
    EXPECT_NEAR(gaps[gaps.size() / 2], level_step(1.5), 0.0011);  // within the 1 mm rounding
  }
}

/// Autocorrelation along rows of the depth residual (depth minus ground truth) at `lag`.
double row_autocorrelation(const Frame& f, int lag) {
  std::vector<double> r(f.size(), std::nan(""));
  double mean = 0;
  int n = 0;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (valid(f.depth[i])) r[i] = f.depth[i] - f.gt_depth[i], mean += r[i], ++n;
  mean /= n;
  double c0 = 0, c = 0;
  int n0 = 0, nc = 0;
  for (int v = 0; v < f.height(); ++v)
    for (int u = 0; u + lag < f.width(); ++u) {
      const std::size_t i = std::size_t(v) * std::size_t(f.width()) + std::size_t(u);
      if (std::isnan(r[i])) continue;
      c0 += (r[i] - mean) * (r[i] - mean), ++n0;
      if (!std::isnan(r[i + std::size_t(lag)])) c += (r[i] - mean) * (r[i + lag] - mean), ++nc;
    }
  return (c / nc) / (c0 / n0);
}

TEST(StructuredLight, NeighboursShareTheirErrorOverTheWindow) {
  // A finer lattice than the Kinect's 1/8 px, so the IR noise, not the rounding, makes the
  // error (the matcher's own error is below 1/8 px); no device distortion, so what correlates
  // is the window alone: strongly at 1 px, little beyond the 9 px window.
  NoiseConfig c = structured_light();
  c.distortion.enabled = false;
  c.quantization.steps_per_px = 64;
  const Frame f = render(scene(plane(2.5, 30), "kinect-vga"), c);
  const double r1 = row_autocorrelation(f, 1), r16 = row_autocorrelation(f, 16);
  EXPECT_GT(r1, 0.6);
  EXPECT_LT(r16, 0.25);
  // The per-pixel stages' white noise does not correlate at all.
  const Frame white = render(scene(plane(2.5, 30), "kinect-vga"), kinect());
  EXPECT_LT(std::abs(row_autocorrelation(white, 1)), 0.1);
}

TEST(StructuredLight, DeviceDistortionCorrelatesBeyondTheWindow) {
  NoiseConfig c = structured_light();
  c.distortion.amplitude_px = 0.1;
  const Frame f = render(scene(plane(2.0), "kinect-vga"), c);
  EXPECT_GT(row_autocorrelation(f, 32), 0.3);
}

std::string plane_with_reflectance(double z, double reflectance) {
  return "  - {name: plane, shape: {type: plane, size: [40, 40]}, ir_reflectance: " +
         std::to_string(reflectance) + ", pose: {position: [" + std::to_string(z) +
         ", 0, 0], rotation_deg: [0, 90, 0]}}\n";
}

double valid_fraction(const Frame& f) {
  int n = 0;
  for (float z : f.depth) n += valid(z);
  return double(n) / double(f.size());
}

TEST(StructuredLight, DarkSurfacesReturnNothing) {
  const NoiseConfig c = structured_light();
  EXPECT_GT(valid_fraction(render(scene(plane_with_reflectance(2.0, 1.0), "kinect-vga"), c)), 0.9);
  EXPECT_LT(valid_fraction(render(scene(plane_with_reflectance(2.0, 0.0), "kinect-vga"), c)), 0.01);
  // Dimmer with distance: a dark grey that returns at 1 m is lost at 4 m.
  EXPECT_GT(valid_fraction(render(scene(plane_with_reflectance(1.0, 0.08), "kinect-vga"), c)), 0.8);
  EXPECT_LT(valid_fraction(render(scene(plane_with_reflectance(4.0, 0.08), "kinect-vga"), c)), 0.2);
}

TEST(StructuredLight, ShadowBesideAStepEdgeKeepsItsBaselineWidth) {
  // The box face at 1.0 m before the wall at 1.5 m: the projector cannot light a band
  // f b (1/1.0 - 1/1.5) = 14.5 px wide left of the box. Windows that straddle an edge fail to
  // match or take the stronger side; on a median row the band of no return is the shadow
  // within a pixel.
  const Frame f = render(scene(kStepEdge, "kinect-vga"), structured_light());
  const int W = f.width();
  std::vector<int> widths;
  for (int v = f.height() / 2 - 60; v <= f.height() / 2 + 60; ++v) {
    int first = 0;
    while (first < W && !(f.gt_depth[std::size_t(v) * W + first] < 1.25f)) ++first;
    if (first >= W) continue;
    // Pixels of no return around the edge: the shadow, less what the box's windows take of it,
    // plus what the wall's and the box's windows lose at its sides.
    int dark = 0;
    for (int u = std::max(0, first - 30); u < std::min(W, first + 10); ++u)
      dark += !valid(f.depth[std::size_t(v) * W + u]);
    widths.push_back(dark);
  }
  ASSERT_GT(widths.size(), 50u);
  std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
  EXPECT_NEAR(widths[widths.size() / 2], 580.0 * 0.075 * (1 / 1.0 - 1 / 1.5), 1.0);
}

/// Fraction of the pixels valid in both frames whose depth differs, over `region` (the pixels
/// whose ground truth lies nearer than `nearer_than`, or all).
double changed_fraction(const Frame& a, const Frame& b, float nearer_than = 1e9f) {
  int n = 0, changed = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!valid(a.depth[i]) || !valid(b.depth[i]) || !(a.gt_depth[i] < nearer_than)) continue;
    ++n;
    changed += a.depth[i] != b.depth[i];
  }
  return n > 0 ? double(changed) / n : 1.0;
}

TEST(StructuredLight, SpeckleStaysWithTheSurfaceWhileNothingMoves) {
  // Speckle is fixed by the surface and the optics: with the sensor noise off, a static scene
  // gives the same depth in every frame; with it on, only part of the pixels flicker.
  NoiseConfig c = structured_light();
  c.ir.read_noise = c.ir.shot_noise = 0;
  const std::string yaml = scene(kClutter, "kinect-vga");
  const Frame f0 = render(yaml, c, 0), f1 = render(yaml, c, 1);
  EXPECT_TRUE(same_bytes(f0.depth.data(), f1.depth.data(), f0.size() * sizeof(float)));
  const Frame n0 = render(yaml, structured_light(), 0), n1 = render(yaml, structured_light(), 1);
  const double flicker = changed_fraction(n0, n1);
  EXPECT_GT(flicker, 0.0);
  EXPECT_LT(flicker, 0.35);
  // Another seed is another realization of the speckle.
  std::string reseeded = yaml;
  reseeded.replace(reseeded.find("seed: 3"), 7, "seed: 4");
  EXPECT_GT(changed_fraction(f0, render(reseeded, c, 0)), 0.05);
}

TEST(StructuredLight, SpeckleOfAMovingObjectChangesWithItsPose) {
  // A ball rolling sideways in front of a static wall: the wall keeps its pattern, the ball's
  // pixels (in both frames) see new speckle, so far more of them change depth.
  NoiseConfig c = structured_light();
  c.ir.read_noise = c.ir.shot_noise = 0;
  const std::string yaml =
      "sensor: kinect-vga\nseed: 3\nfps: 30\nframes: 2\n" + std::string(kCamera) +
      "objects:\n"
      "  - {name: wall, shape: {type: plane, size: [9, 9]}, pose: {position: [2.5, 0, 0], "
      "rotation_deg: [0, 90, 0]}}\n"
      "  - name: ball\n    shape: {type: sphere, radius: 0.3}\n    trajectory:\n"
      "      - {t: 0.0, position: [1.5, 0.0, 0]}\n      - {t: 1.0, position: [1.5, 0.01, 0]}\n";
  const Frame f0 = render(yaml, c, 0), f1 = render(yaml, c, 1);
  EXPECT_GT(changed_fraction(f0, f1, 2.4f), 0.05);
  // The wall, away from the ball's edge and shadow: unchanged.
  int n = 0, changed = 0;
  for (std::size_t i = 0; i < f0.size(); ++i) {
    const int u = int(i % std::size_t(f0.width()));
    if (u > 60 || !valid(f0.depth[i]) || !valid(f1.depth[i])) continue;
    ++n;
    changed += f0.depth[i] != f1.depth[i];
  }
  ASSERT_GT(n, 10000);
  EXPECT_EQ(changed, 0);
}

TEST(StructuredLight, ByteIdenticalForOneAndTwoThreads) {
  for (const char* sensor : {"kinect-vga", "kinect-qvga"}) {
    SCOPED_TRACE(sensor);
    const std::string yaml = scene(kClutter, sensor);
    const Frame one = render(yaml, structured_light(), 0, RenderOptions{1});
    const Frame two = render(yaml, structured_light(), 0, RenderOptions{2});
    EXPECT_TRUE(same_bytes(one.depth.data(), two.depth.data(), one.size() * sizeof(float)));
    EXPECT_TRUE(
        same_bytes(one.points.data(), two.points.data(), one.size() * sizeof(Eigen::Vector3f)));
  }
}

TEST(StructuredLight, GroundTruthStaysUntouched) {
  const std::string yaml = scene(kClutter, "kinect-vga");
  const Frame clean = render(yaml, NoiseConfig{});
  const Frame noisy = render(yaml, structured_light());
  EXPECT_TRUE(same_bytes(clean.gt_depth.data(), noisy.gt_depth.data(), clean.size() * 4));
  EXPECT_EQ(clean.instance_id, noisy.instance_id);
  EXPECT_EQ(clean.class_id, noisy.class_id);
}

}  // namespace
}  // namespace kinsim
