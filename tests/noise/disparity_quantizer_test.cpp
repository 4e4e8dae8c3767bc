/// Disparity quantization: depths on the 1/8 px lattice z = 8 f b / n, in whole millimetres.

#include <gtest/gtest.h>

#include <map>

#include "noise_test_scenes.hpp"

namespace kinsim {
namespace {

using namespace test;

TEST(DisparityQuantizer, LevelsAreEightFbOverAnInteger) {
  DisparityQuantizationConfig c;
  c.depth_unit = 0;
  const DisparityQuantizer q(c);
  const double fb = 580 * 0.075;
  for (double z = 0.5; z < 5; z += 0.00731) {
    const double level = q.quantize(float(z), fb);
    const double n = 8 * fb / level;
    EXPECT_NEAR(n, std::round(n), 1e-4) << z;
    EXPECT_LE(std::abs(level - z), 0.5 * q.step_at(z, fb) * 1.01 + 1e-6) << z;  // the nearest
  }
  // Adjacent levels are z^2 / (8 f b) apart: 2.9 mm at 1 m, 11.5 mm at 2 m, 46 mm at 4 m.
  for (auto [z, step] : {std::pair{1.0, 2.87e-3}, {2.0, 11.49e-3}, {4.0, 45.98e-3}}) {
    const double near = q.quantize(float(z), fb);
    const double far = q.quantize(float(near + 0.6 * q.step_at(z, fb)), fb);  // the next level
    EXPECT_NEAR(far - near, near * far / (8 * fb), 1e-6);  // exactly, between levels n, n - 1
    EXPECT_NEAR(far - near, step, 0.02 * step);
    EXPECT_NEAR(q.step_at(z, fb), step, 0.002 * step);
  }
}

TEST(DisparityQuantizer, ReportsWholeMillimetres) {
  const DisparityQuantizer q(DisparityQuantizationConfig{});
  for (double z = 0.5; z < 5; z += 0.0173) {
    const double mm = q.quantize(float(z), 43.5) * 1000.0;
    EXPECT_NEAR(mm, std::round(mm), 1e-3) << z;
  }
  EXPECT_TRUE(std::isnan(q.quantize(0.0f, 43.5)));
  EXPECT_TRUE(std::isnan(q.quantize(1e6f, 43.5)));  // disparity rounds to 0
}

/// Distinct depths of a rendered plane facing the sensor at z.
std::vector<double> levels(const std::string& sensor, double z) {
  NoiseConfig c = kinect();
  c.quantization.depth_unit = 0;
  c.lateral.enabled = false;
  const Frame f = render(scene(plane(z), sensor), c);
  std::map<float, int> count;
  for (float d : f.depth)
    if (valid(d)) ++count[d];
  std::vector<double> out;
  for (auto [d, n] : count)
    if (n >= 20) out.push_back(d);
  return out;
}

TEST(DisparityQuantizer, RenderedPlanesSitOnTheVgaLatticeAtBothResolutions) {
  const double fb = 580 * 0.075;  // QVGA depth is VGA disparity downsampled: f stays 580
  for (const char* sensor : {"kinect-vga", "kinect-qvga"})
    for (double z : {1.0, 2.0, 3.5}) {
      SCOPED_TRACE(std::string(sensor) + " at " + std::to_string(z));
      const std::vector<double> l = levels(sensor, z);
      ASSERT_GE(l.size(), 3u);
      for (std::size_t k = 0; k < l.size(); ++k) {
        const double n = 8 * fb / l[k];
        EXPECT_NEAR(n, std::round(n), 1e-3);
        if (k > 0) {
          const double mid = 0.5 * (l[k] + l[k - 1]);
          EXPECT_NEAR(l[k] - l[k - 1], mid * mid / (8 * fb), 0.03 * mid * mid / (8 * fb));
        }
      }
    }
}

}  // namespace
}  // namespace kinsim
