/// The ball footprint holds every neighbour (its scan counts exactly the points the window
/// search finds, whatever the intrinsics), and the SIMD moments equal the sums over those
/// neighbours.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/io/pcd_cloud.hpp"
#include "core/normals/ball_footprint.hpp"
#include "core/normals/ball_moments.hpp"
#include "core/search/organized_search.hpp"
#include "tests/core/synthetic_cloud.hpp"

namespace {

using namespace kinsim::core;

/// A quarter-resolution frame with a card at 0.15 m in the top-left corner and one at 2 cm (the
/// 5 cm ball reaches the camera plane there, so the footprint is the whole frame).
OrganizedCloud near_and_far_frame() {
  OrganizedCloud cloud = kinsim::testing::synthetic_frame(160, 120);
  auto card = [&](int u0, int u1, int v0, int v1, double z) {
    for (int v = v0; v < v1; ++v)
      for (int u = u0; u < u1; ++u)
        cloud.points[std::size_t(v) * cloud.width + u] =
            Eigen::Vector3d((u - cloud.intrinsics.cx) / cloud.intrinsics.fx * z,
                            (v - cloud.intrinsics.cy) / cloud.intrinsics.fy * z, z)
                .cast<float>();
  };
  card(0, 40, 0, 30, 0.15);
  card(150, 160, 110, 120, 0.02);
  return cloud;
}

/// Every `step`-th point: the footprint scan's count and sums against the window search's
/// neighbour list (sums in double, centred on the query as the scan centres them).
void expect_same_neighbourhoods(const OrganizedCloud& cloud, std::size_t step) {
  const OrganizedWindowSearch search(cloud);
  const BallFootprint footprint(cloud.intrinsics, search.grid_error_px(), cloud.width,
                                cloud.height);
  const CoordinateGrid grid(cloud);
  BallRows rows;
  std::vector<int> indices;
  std::vector<float> d2;
  std::size_t checked = 0, neighbours = 0;
  for (const float r : {0.01f, 0.03f, 0.05f, 0.2f}) {
    for (std::size_t i = 0; i < cloud.size(); i += step) {
      const Eigen::Vector3f& q = cloud.points[i];
      if (!q.allFinite()) continue;
      footprint.rows(q, r, rows);
      const BallMoments m = ball_moments(grid, q, r, rows);
      search.radius_search(i, r, indices, d2);
      ASSERT_EQ(m.count, int(indices.size())) << "point " << i << " r=" << r;
      double sums[9] = {};
      double scale = 0;
      for (const int j : indices) {
        const Eigen::Vector3d d = (cloud.points[j] - q).cast<double>();
        const double s[9] = {d.x() * d.x(), d.x() * d.y(), d.x() * d.z(),
                             d.y() * d.y(), d.y() * d.z(), d.z() * d.z(),
                             d.x(),         d.y(),         d.z()};
        for (int k = 0; k < 9; ++k) sums[k] += s[k];
        scale += d.norm() + d.squaredNorm();
      }
      /// Float sums of n terms: a relative error of a few n·ε of the summed magnitudes.
      for (int k = 0; k < 9; ++k)
        ASSERT_NEAR(m.sums[k], sums[k], 1e-6 * scale + 1e-12) << "point " << i << " sum " << k;
      ++checked;
      neighbours += indices.size();
    }
  }
  EXPECT_GT(checked, cloud.size() / step);
  EXPECT_GT(neighbours, 10 * checked);
}

TEST(BallFootprint, HoldsEveryNeighbour) {
  expect_same_neighbourhoods(near_and_far_frame(), 3);
}

TEST(BallFootprint, HoldsEveryNeighbourWithWrongIntrinsics) {
  OrganizedCloud cloud = near_and_far_frame();
  cloud.intrinsics = {150.0, 120.0, 70.0, 65.0};
  expect_same_neighbourhoods(cloud, 5);
}

TEST(BallFootprint, HoldsEveryNeighbourOnARealFrame) {
  /// PCL's Kinect frame, every 4th row and column (intrinsics refitted), so the test stays fast.
  const OrganizedCloud full = to_organized_cloud(
      read_pcd(std::string(KINSIM_TEST_DATA_DIR) + "/table_scene_mug_stereo_textured.pcd"));
  OrganizedCloud cloud;
  cloud.width = full.width / 4;
  cloud.height = full.height / 4;
  for (int v = 0; v < cloud.height; ++v)
    for (int u = 0; u < cloud.width; ++u)
      cloud.points.push_back(full.points[std::size_t(4 * v) * full.width + 4 * u]);
  cloud.intrinsics = estimate_intrinsics(cloud).intrinsics;
  expect_same_neighbourhoods(cloud, 3);
}

TEST(BallFootprint, IsTighterThanTheBoundingSquare) {
  /// A point on the optical axis at 1 m, f = 525: the ball's image is a disc of radius
  /// f·tan(asin(r/z)) = 15.757 px for r = 3 cm around (319.5, 239.5), so rows and columns
  /// 304..335 and 224..255, and about π·15.757² ≈ 780 pixels in all (the bounding square the
  /// window search scans has 39² = 1521).
  OrganizedCloud cloud;
  cloud.width = 640, cloud.height = 480;
  cloud.intrinsics = {525.0, 525.0, 319.5, 239.5};
  const BallFootprint footprint(cloud.intrinsics, 0.0, cloud.width, cloud.height);
  BallRows rows;
  footprint.rows(Eigen::Vector3f(0.0f, 0.0f, 1.0f), 0.03f, rows);
  EXPECT_EQ(rows.row0, 224);
  ASSERT_EQ(rows.count, 32);
  std::size_t pixels = 0;
  for (int k = 0; k < rows.count; ++k)
    pixels += std::size_t(std::max(0, rows.last[k] - rows.first[k] + 1));
  EXPECT_NEAR(double(pixels), 780.0, 40.0);
  EXPECT_EQ(rows.first[239 - rows.row0], 304);
  EXPECT_EQ(rows.last[239 - rows.row0], 335);
}

TEST(BallMoments, APairScanGivesEachQueryItsOwnSums) {
  /// Two queries scanned over a footprint that holds both balls (the whole frame here) get
  /// bit for bit what each gets from its own footprint.
  const OrganizedCloud cloud = near_and_far_frame();
  const CoordinateGrid grid(cloud);
  const BallFootprint footprint(cloud.intrinsics, 0.0, cloud.width, cloud.height);
  const BallFootprint unbounded(cloud.intrinsics, std::numeric_limits<double>::infinity(),
                                cloud.width, cloud.height);
  BallRows own, all;
  std::size_t compared = 0;
  for (std::size_t i = 0; i + 5 < cloud.size(); i += 37) {
    const Eigen::Vector3f &a = cloud.points[i], &b = cloud.points[i + 5];
    if (!a.allFinite() || !b.allFinite()) continue;
    unbounded.rows(a, 0.05f, all);
    BallMoments pa, pb;
    ball_moments_pair(grid, a, b, 0.05f, all, pa, pb);
    footprint.rows(a, 0.05f, own);
    const BallMoments sa = ball_moments(grid, a, 0.05f, own);
    footprint.rows(b, 0.05f, own);
    const BallMoments sb = ball_moments(grid, b, 0.05f, own);
    ASSERT_EQ(pa.count, sa.count);
    ASSERT_EQ(pb.count, sb.count);
    for (int k = 0; k < 9; ++k) {
      ASSERT_EQ(pa.sums[k], sa.sums[k]) << i;
      ASSERT_EQ(pb.sums[k], sb.sums[k]) << i;
    }
    compared += sa.count > 10;
  }
  EXPECT_GT(compared, 100u);
}

}  // namespace
