/// The view's metric extent in the gravity frame, and the object VFH's distance-scaled normal
/// radius.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "recognition/global/object_vfh.hpp"
#include "recognition/global/view_extent.hpp"

namespace kinsim::recognition {
namespace {

/// A camera at (-3, 0, 1) in the world, looking along +x (optical z), image x to -y, image y
/// down: the dataset's optical-frame convention.
Eigen::Isometry3d camera_at_minus_x() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(0, -1, 0);  // optical x
  r.col(1) = Eigen::Vector3d(0, 0, -1);  // optical y
  r.col(2) = Eigen::Vector3d(1, 0, 0);   // optical z
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = Eigen::Vector3d(-3, 0, 1);
  return t;
}

TEST(ViewExtent, MeasuresTopHeightAndWidthAcrossTheLineOfSight) {
  // A board 0.8 m wide (world y), 0.2 m deep (x), from 0.1 to 0.7 m above the floor, sampled
  // on a grid, expressed in the camera frame.
  const Eigen::Isometry3d camera = camera_at_minus_x();
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i <= 100; ++i)
    for (int j = 0; j <= 100; ++j)
      for (int k = 0; k <= 4; ++k) {
        const Eigen::Vector3d w(-0.1 + 0.05 * k, -0.4 + 0.008 * i, 0.1 + 0.006 * j);
        points.push_back((camera.inverse() * w).cast<float>());
      }
  points.push_back(Eigen::Vector3f::Constant(NAN));
  const ViewExtent e = view_extent(points, camera);
  // Quantiles 2% .. 98% of uniform spans: 96% of each span; the top at 98% of the height.
  EXPECT_NEAR(e.top, 0.1 + 0.98 * 0.6, 0.01);
  EXPECT_NEAR(e.height, 0.96 * 0.6, 0.01);
  EXPECT_NEAR(e.width, 0.96 * 0.8, 0.01);
  // Noise along the line of sight (world x here) leaves the figures alone.
  std::mt19937_64 rng(1);
  std::normal_distribution<float> noise(0.0f, 0.05f);
  std::vector<Eigen::Vector3f> noisy = points;
  for (Eigen::Vector3f& p : noisy) p.z() += noise(rng);  // optical z = world x
  const ViewExtent n = view_extent(noisy, camera);
  EXPECT_NEAR(n.top, e.top, 1e-4);
  EXPECT_NEAR(n.height, e.height, 1e-4);
  EXPECT_NEAR(n.width, e.width, 0.005);
  EXPECT_THROW(view_extent({Eigen::Vector3f::Constant(NAN)}, camera), std::invalid_argument);
}

TEST(ObjectVfh, DistanceScaledRadiusIsTheFixedRadiusAtThatDistance) {
  // A curved patch 3 m away: median range 3 m, so 3 cm/m means a 9 cm radius.
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) {
      const float x = -0.3f + 0.01f * i, y = -0.3f + 0.01f * j;
      points.emplace_back(x, y, 3.0f - 0.5f * (x * x + y * y));
    }
  const float median = median_range(points, Eigen::Vector3f::Zero());
  EXPECT_NEAR(median, 3.0f, 0.05f);
  ObjectVfhOptions scaled, fixed;
  scaled.normal_radius_per_metre = 0.03f;
  fixed.normal_radius = 0.03f * median;
  EXPECT_EQ(object_vfh(points, scaled), object_vfh(points, fixed));
  EXPECT_NE(object_vfh(points, scaled), object_vfh(points, ObjectVfhOptions{}));
  // Near objects keep the fixed radius: max(5 cm, 3 cm/m x 1 m).
  std::vector<Eigen::Vector3f> near = points;
  for (Eigen::Vector3f& p : near) p.z() -= 2.0f;
  EXPECT_EQ(object_vfh(near, scaled), object_vfh(near, ObjectVfhOptions{}));
}

}  // namespace
}  // namespace kinsim::recognition
