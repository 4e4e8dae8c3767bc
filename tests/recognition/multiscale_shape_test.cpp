#include "recognition/local/multiscale_shape.hpp"

#include <cmath>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "core/search/organized_search.hpp"

namespace kinsim::recognition {
namespace {

/// An analytic surface f(p) = 0 (f < 0 inside) seen by a noise-free VGA pinhole camera at the
/// origin looking along +z: every pixel's ray is bisected onto the surface, the normal is the
/// gradient turned towards the camera. Only the 221 x 221 pixels around the image centre are
/// cast (at 1 m they hold the 16 cm of the widest scale tested).
struct AnalyticView {
  core::OrganizedCloud cloud;
  std::vector<Eigen::Vector3f> normals;

  explicit AnalyticView(const std::function<double(const Eigen::Vector3d&)>& f) {
    cloud.width = 640;
    cloud.height = 480;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    cloud.points.assign(640 * 480, Eigen::Vector3f::Constant(nan));
    normals = cloud.points;
    for (int v = 240 - 110; v <= 240 + 110; ++v)
      for (int u = 320 - 110; u <= 320 + 110; ++u) {
        const Eigen::Vector3d ray((u - 319.5) / 580.0, (v - 239.5) / 580.0, 1.0);
        double near = 0.5, far = 0.5;
        bool hit = false;
        for (double t = 0.5; t < 1.5; t += 0.002)  // the first crossing into the surface
          if (f(t * ray) < 0) {
            near = t - 0.002, far = t, hit = true;
            break;
          }
        if (!hit) continue;
        for (int k = 0; k < 50; ++k) {
          const double mid = 0.5 * (near + far);
          (f(mid * ray) < 0 ? far : near) = mid;
        }
        const Eigen::Vector3d p = far * ray;
        Eigen::Vector3d g;
        for (int a = 0; a < 3; ++a) {
          Eigen::Vector3d e = Eigen::Vector3d::Zero();
          e[a] = 1e-6;
          g[a] = (f(p + e) - f(p - e)) / 2e-6;
        }
        g.normalize();
        if (g.dot(p) > 0) g = -g;
        const std::size_t i = std::size_t(v) * 640 + std::size_t(u);
        cloud.points[i] = p.cast<float>();
        normals[i] = g.cast<float>();
      }
  }

  /// The values at the pixel nearest the image centre, scale `scale`.
  std::array<float, kShapeValuesPerScale> at_centre(std::size_t scale, float radius = 0.04f) {
    const core::OrganizedWindowSearch search(cloud);
    const core::DescriptorInput in{cloud.points, normals, search};
    const MultiScaleShape all = multiscale_shape(in, 240 * 640 + 320, radius);
    std::array<float, kShapeValuesPerScale> out;
    std::copy_n(all.begin() + std::ptrdiff_t(scale * kShapeValuesPerScale), kShapeValuesPerScale,
                out.begin());
    return out;
  }
};

constexpr std::size_t kOffset = 5, kCurvature = 6, kRatio = 7;

TEST(MultiScaleShape, CylinderBendsOneWayWithNormalsOnAGreatCircle) {
  // Axis along the image's v direction (y), radius 0.15 m, 1 m away.
  AnalyticView view(
      [](const Eigen::Vector3d& p) { return std::hypot(p.x(), p.z() - 1.15) - 0.15; });
  // A least-squares quadric over a disc of radius r on the arc z = x^2 / 2R + x^4 / 8R^3 takes
  // in the quartic term: the curvature reads high by 3/16 (r / R)^2 (1.3% at r, 5.3% at 2 r).
  for (std::size_t scale : {0u, 1u}) {
    const auto s = view.at_centre(scale);
    const double r = 0.04 * double(1 << scale), bias = 1 + 3.0 / 16 * (r / 0.15) * (r / 0.15);
    EXPECT_NEAR(std::abs(s[kCurvature]), bias * r / 0.15, 0.01 * r / 0.15) << scale;
    EXPECT_NEAR(s[kRatio], 0.0, 0.05) << scale;
    EXPECT_LT(s[kOffset], 0.05) << scale;
  }
}

TEST(MultiScaleShape, SphereBendsEquallyBothWays) {
  AnalyticView view(
      [](const Eigen::Vector3d& p) { return (p - Eigen::Vector3d(0, 0, 1.2)).norm() - 0.2; });
  const auto s = view.at_centre(1);
  EXPECT_NEAR(std::abs(s[kCurvature]), 0.08 / 0.2, 0.02);
  EXPECT_NEAR(s[kRatio], 1.0, 0.05);
  EXPECT_GT(s[kOffset], 0.7);  // normals fill a cap: the least scatter is along the mean
}

TEST(MultiScaleShape, ConeNormalsLieOnASmallCircle) {
  // Axis along y, apex above the image centre, half angle 20 degrees: its normals all make
  // 70 degrees with the axis, so the plane through their tips is sin(20°) off the centre.
  const double half = 20.0 * 3.14159265358979 / 180.0;
  AnalyticView view([half](const Eigen::Vector3d& p) {
    const double along = p.y() + 0.35;  // apex at y = -0.35 (image up), the cone opens down
    return std::hypot(p.x(), p.z() - 1.2) * std::cos(half) - along * std::sin(half);
  });
  const auto s = view.at_centre(2);
  EXPECT_NEAR(s[kOffset], std::sin(half), 0.05);
  EXPECT_NEAR(s[kRatio], 0.0, 0.08);
  // The cylinder's great circle for contrast: the offset is what tells them apart.
  AnalyticView cylinder(
      [](const Eigen::Vector3d& p) { return std::hypot(p.x(), p.z() - 1.2) - 0.128; });
  EXPECT_LT(cylinder.at_centre(2)[kOffset], 0.05);
}

}  // namespace
}  // namespace kinsim::recognition
