/// The organized window search returns exactly the brute-force neighbour sets, in the same
/// order, whatever the intrinsics it is given; estimate_intrinsics recovers the grid's.

#include <gtest/gtest.h>

#include <cmath>

#include "core/search/organized_search.hpp"
#include "tests/core/synthetic_cloud.hpp"

namespace {

using namespace kinsim::core;

/// A quarter-resolution frame keeps brute force cheap; f is scaled with it. Near depths are
/// added by a fronto-parallel card at 0.15 m in the top-left corner, so balls reach the border.
OrganizedCloud small_frame() {
  OrganizedCloud cloud = kinsim::testing::synthetic_frame(160, 120);
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 40; ++u) {
      const double z = 0.15;
      cloud.points[std::size_t(v) * cloud.width + u] =
          Eigen::Vector3d((u - cloud.intrinsics.cx) / cloud.intrinsics.fx * z,
                          (v - cloud.intrinsics.cy) / cloud.intrinsics.fy * z, z)
              .cast<float>();
    }
  return cloud;
}

void expect_same_as_brute_force(const OrganizedCloud& cloud, const RadiusSearch& window) {
  const BruteForceSearch brute(cloud.points);
  std::vector<int> a, b;
  std::vector<float> da, db;
  std::size_t nonempty = 0;
  for (const float r : {0.01f, 0.03f, 0.2f}) {
    for (std::size_t i = 0; i < cloud.size(); i += 7) {
      window.radius_search(i, r, a, da);
      brute.radius_search(i, r, b, db);
      ASSERT_EQ(a, b) << "point " << i << " r=" << r;
      ASSERT_EQ(da, db);
      nonempty += !a.empty();
    }
  }
  EXPECT_GT(nonempty, cloud.size() / 7);
}

TEST(OrganizedWindowSearch, EqualsBruteForce) {
  const OrganizedCloud cloud = small_frame();
  const OrganizedWindowSearch search(cloud);
  EXPECT_LT(search.grid_error_px(), 1e-3);
  expect_same_as_brute_force(cloud, search);
}

TEST(OrganizedWindowSearch, StaysExactWithWrongIntrinsics) {
  OrganizedCloud cloud = small_frame();
  cloud.intrinsics = {150.0, 120.0, 70.0, 65.0};
  const OrganizedWindowSearch search(cloud);
  EXPECT_GT(search.grid_error_px(), 1.0);
  expect_same_as_brute_force(cloud, search);
}

TEST(OrganizedWindowSearch, NeighboursSortedAndSelfFirst) {
  const OrganizedCloud cloud = small_frame();
  const OrganizedWindowSearch search(cloud);
  std::vector<int> idx;
  std::vector<float> d;
  const std::size_t i = 60 * cloud.width + 80;
  search.radius_search(i, 0.05f, idx, d);
  ASSERT_FALSE(idx.empty());
  EXPECT_EQ(idx[0], int(i));
  EXPECT_EQ(d[0], 0.0f);
  EXPECT_TRUE(std::is_sorted(d.begin(), d.end()));
}

TEST(OrganizedWindowSearch, InvalidQueryHasNoNeighbours) {
  const OrganizedCloud cloud = small_frame();
  std::size_t invalid = 0;
  while (cloud.valid(invalid)) ++invalid;
  std::vector<int> idx{1, 2};
  std::vector<float> d{1, 2};
  OrganizedWindowSearch(cloud).radius_search(invalid, 0.05f, idx, d);
  EXPECT_TRUE(idx.empty());
  EXPECT_TRUE(d.empty());
}

TEST(EstimateIntrinsics, RecoversThePinhole) {
  const OrganizedCloud cloud = kinsim::testing::synthetic_frame(160, 120);
  const FittedIntrinsics fit = estimate_intrinsics(cloud);
  EXPECT_NEAR(fit.intrinsics.fx, cloud.intrinsics.fx, 1e-3);
  EXPECT_NEAR(fit.intrinsics.fy, cloud.intrinsics.fy, 1e-3);
  EXPECT_NEAR(fit.intrinsics.cx, cloud.intrinsics.cx, 1e-3);
  EXPECT_NEAR(fit.intrinsics.cy, cloud.intrinsics.cy, 1e-3);
  EXPECT_LT(fit.max_error_px, 1e-3);
}

}  // namespace
