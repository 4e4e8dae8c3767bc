/// The run sweep's window holds every neighbour of every lane (its counts equal the window
/// search's, whatever the intrinsics), and each lane's sums are the float sums of its
/// neighbours added one after another in image order, bit for bit, whatever window is swept.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/io/pcd_cloud.hpp"
#include "core/normals/run_moments.hpp"
#include "core/search/organized_search.hpp"
#include "tests/core/synthetic_cloud.hpp"

namespace {

using namespace kinsim::core;

/// A quarter-resolution frame with a card at 0.15 m in the top-left corner and one at 2 cm (the
/// 5 cm ball reaches the camera plane there: those lanes get no window).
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

/// Image-order float sums of the neighbours the window search lists, centred on the query.
void reference_sums(const OrganizedCloud& cloud, std::size_t i, std::vector<int> indices,
                    float (&sums)[9]) {
  std::sort(indices.begin(), indices.end());
  std::fill(sums, sums + 9, 0.0f);
  const Eigen::Vector3f& q = cloud.points[i];
  for (const int j : indices) {
    const float x = cloud.points[j].x() - q.x(), y = cloud.points[j].y() - q.y(),
                z = cloud.points[j].z() - q.z();
    const float t[9] = {x * x, x * y, x * z, y * y, y * z, z * z, x, y, z};
    for (int k = 0; k < 9; ++k) sums[k] += t[k];
  }
}

/// Every `row_step`-th row, all runs: counts and sums against the window search.
void expect_same_neighbourhoods(const OrganizedCloud& cloud, int row_step) {
  const OrganizedWindowSearch search(cloud);
  const CoordinatePlanes planes(cloud);
  std::vector<int> indices;
  std::vector<float> d2;
  std::size_t checked = 0, neighbours = 0, unbounded_lanes = 0;
  RunMoments m;
  for (const float r : {0.01f, 0.03f, 0.05f, 0.2f}) {
    for (int v = 0; v < cloud.height; v += row_step) {
      for (int u0 = 0; u0 < cloud.width; u0 += kRunLanes) {
        unsigned unbounded = 0;
        const RunWindow w =
            run_window(planes, cloud.intrinsics, search.grid_error_px(), v, u0, r, unbounded);
        run_moments(planes, v, u0, w, r, m);
        for (int k = 0; k < kRunLanes && u0 + k < cloud.width; ++k) {
          const std::size_t i = std::size_t(v) * cloud.width + std::size_t(u0 + k);
          if (!cloud.points[i].allFinite()) {
            ASSERT_EQ(m.count[k], 0);
            continue;
          }
          if (unbounded >> k & 1u) {
            ++unbounded_lanes;
            continue;
          }
          search.radius_search(i, r, indices, d2);
          ASSERT_EQ(m.count[k], int(indices.size())) << "point " << i << " r=" << r;
          float sums[9];
          reference_sums(cloud, i, indices, sums);
          for (int s = 0; s < 9; ++s)
            ASSERT_EQ(m.sums[s][k], sums[s]) << "point " << i << " r=" << r << " sum " << s;
          ++checked;
          neighbours += indices.size();
        }
      }
    }
  }
  EXPECT_GT(checked, std::size_t(cloud.width) * cloud.height / row_step);
  EXPECT_GT(neighbours, 10 * checked);
}

TEST(RunMoments, WindowHoldsEveryNeighbourAndSumsInImageOrder) {
  expect_same_neighbourhoods(near_and_far_frame(), 3);
}

TEST(RunMoments, WindowHoldsEveryNeighbourWithWrongIntrinsics) {
  OrganizedCloud cloud = near_and_far_frame();
  cloud.intrinsics = {150.0, 120.0, 70.0, 65.0};
  expect_same_neighbourhoods(cloud, 5);
}

TEST(RunMoments, WindowHoldsEveryNeighbourOnARealFrame) {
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

TEST(RunMoments, LanesNearTheCameraHaveNoWindow) {
  /// The 2 cm card in the bottom-right corner: a 5 cm ball there reaches the camera plane.
  const OrganizedCloud cloud = near_and_far_frame();
  const CoordinatePlanes planes(cloud);
  unsigned unbounded = 0;
  run_window(planes, cloud.intrinsics, 0.0, 115, 144, 0.05f, unbounded);
  EXPECT_EQ(unbounded, 0xFFC0u);  // columns 150..159 are lanes 6..15
}

}  // namespace
