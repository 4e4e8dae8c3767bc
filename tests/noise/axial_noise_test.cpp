/// Axial noise against Nguyen, Izadi & Lovell 2012.

#include <gtest/gtest.h>

#include "noise_test_scenes.hpp"

namespace kinsim {
namespace {

using namespace test;

TEST(AxialNoise, SigmaIsNguyensCurve) {
  const AxialNoise a(AxialNoiseConfig{});
  // The values the paper's fit gives at normal incidence: 1.9 mm at 1 m, 6.1 at 2 m, 14 at 3 m.
  EXPECT_NEAR(a.sigma(1.0, 0), 1.884e-3, 1e-6);
  EXPECT_NEAR(a.sigma(2.0, 0), 6.064e-3, 1e-6);
  EXPECT_NEAR(a.sigma(3.0, 0), 14.044e-3, 1e-6);
  // The angular term: 0.0001 / sqrt(z) * theta^2 / (pi/2 - theta)^2.
  const double t = 70 * M_PI / 180;
  EXPECT_NEAR(a.sigma(1.5, t) - a.sigma(1.5, 0),
              1e-4 / std::sqrt(1.5) * t * t / std::pow(M_PI / 2 - t, 2), 1e-9);
  EXPECT_TRUE(std::isfinite(a.sigma(1.5, M_PI / 2)));
  // sigma_at, in the pixel loop's terms (cos theta), agrees.
  for (double deg : {0.0, 20.0, 45.0, 60.0, 75.0, 85.0, 88.0}) {
    const double th = deg * M_PI / 180;
    EXPECT_NEAR(a.sigma_at(2.0f, float(std::cos(th))), a.sigma(2.0, th),
                1e-6 * a.sigma(2.0, th) + 1e-9)
        << deg;
  }
}

/// Standard deviation of depth - truth over a rendered plane with only the axial stage on.
double measured_sigma(double z, double angle_deg, double* expected) {
  NoiseConfig c = kinect();
  c.lateral.enabled = c.shadow.enabled = c.quantization.enabled = c.dropout.enabled = false;
  const Frame f = render(scene(plane(z, angle_deg), "kinect-vga"), c);
  const AxialNoise a(c.axial);
  double sum = 0, sum2 = 0, e2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!valid(f.depth[i]) || std::abs(f.gt_depth[i] - z) > 0.1 * z) continue;
    const double r = double(f.depth[i]) - f.gt_depth[i];
    const Eigen::Vector3f ray = f.points[i].normalized();
    e2 += std::pow(a.sigma(f.gt_depth[i], std::acos(std::abs(double(f.normals[i].dot(ray))))), 2);
    sum += r, sum2 += r * r, ++n;
  }
  *expected = std::sqrt(e2 / n);
  EXPECT_GT(n, 5000);
  EXPECT_NEAR(sum / n, 0.0, 5 * *expected / std::sqrt(n));  // unbiased
  return std::sqrt(sum2 / n - (sum / n) * (sum / n));
}

TEST(AxialNoise, RenderedPlanesHaveTheFormulasSigma) {
  for (auto [z, angle] : {std::pair{0.8, 0.0}, {2.0, 0.0}, {3.5, 0.0}, {1.5, 60.0}, {1.5, 80.0}}) {
    double expected = 0;
    const double sigma = measured_sigma(z, angle, &expected);
    EXPECT_NEAR(sigma, expected, 0.03 * expected) << z << " m, " << angle << " deg";
  }
}

}  // namespace
}  // namespace kinsim
