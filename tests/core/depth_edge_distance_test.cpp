/// The banded edge distance against PCL's whole-image passes, written out here as
/// IntegralImageNormalEstimation (features/impl/integral_image_normal.hpp) runs them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/io/pcd_cloud.hpp"
#include "core/normals/depth_edge_distance.hpp"
#include "tests/core/synthetic_cloud.hpp"

namespace {

using namespace kinsim::core;

/// PCL's depth-change mask and two-pass chamfer distance over the whole image, uncapped.
std::vector<float> pcl_distance_map(const OrganizedCloud& cloud, float factor) {
  const std::size_t w = cloud.width, h = cloud.height;
  std::vector<unsigned char> mask(w * h, 255);
  for (std::size_t ri = 0; ri + 1 < h; ++ri)
    for (std::size_t ci = 0; ci + 1 < w; ++ci) {
      const std::size_t index = ri * w + ci;
      const float depth = cloud.points[index].z();
      const float depth_r = cloud.points[index + 1].z(), depth_d = cloud.points[index + w].z();
      const float change = factor * (std::abs(depth) + 1.0f) * 2.0f;
      if (std::fabs(depth - depth_r) > change || !std::isfinite(depth) || !std::isfinite(depth_r))
        mask[index] = mask[index + 1] = 0;
      if (std::fabs(depth - depth_d) > change || !std::isfinite(depth) || !std::isfinite(depth_d))
        mask[index] = mask[index + w] = 0;
    }
  std::vector<float> d(w * h);
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = mask[i] == 0 ? 0.0f : float(w + h);
  float* map = d.data();
  for (std::size_t ri = 1; ri < h; ++ri) {
    const float* prev = map + (ri - 1) * w;
    float* cur = map + ri * w;
    for (std::size_t ci = 1; ci < w; ++ci) {
      const float m = std::min(std::min(prev[ci - 1] + 1.4f, prev[ci] + 1.0f),
                               std::min(cur[ci - 1] + 1.0f, prev[ci + 1] + 1.4f));
      if (m < cur[ci]) cur[ci] = m;
    }
  }
  for (std::ptrdiff_t ri = std::ptrdiff_t(h) - 2; ri >= 0; --ri) {
    const float* next = map + (ri + 1) * w;
    float* cur = map + ri * w;
    for (std::ptrdiff_t ci = std::ptrdiff_t(w) - 2; ci >= 0; --ci) {
      const float m = std::min(std::min(next[ci - 1] + 1.4f, next[ci] + 1.0f),
                               std::min(cur[ci + 1] + 1.0f, next[ci + 1] + 1.4f));
      if (m < cur[ci]) cur[ci] = m;
    }
  }
  return d;
}

void expect_bands_match_pcl(const OrganizedCloud& cloud, float factor, float cap) {
  const std::vector<float> whole = pcl_distance_map(cloud, factor);
  std::size_t below_cap = 0;
  for (const int band : {1, 7, 32, cloud.height}) {
    std::vector<float> banded(cloud.size());
    for (int r = 0; r < cloud.height; r += band)
      depth_edge_distance(cloud, factor, cap, r, std::min(cloud.height, r + band),
                          banded.data() + std::size_t(r) * cloud.width);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      ASSERT_EQ(banded[i], std::min(whole[i], cap)) << "band " << band << " pixel " << i;
      below_cap += whole[i] < cap && whole[i] > 0;
    }
  }
  EXPECT_GT(below_cap, 1000u);  /// the distances near edges, not only the cap, were compared
}

TEST(DepthEdgeDistance, BandsGivePclsDistanceCappedOnSyntheticFrame) {
  expect_bands_match_pcl(kinsim::testing::synthetic_frame(), 0.02f, 10.0f);
  expect_bands_match_pcl(kinsim::testing::synthetic_frame(160, 120), 0.005f, 20.5f);
}

TEST(DepthEdgeDistance, BandsGivePclsDistanceCappedOnRealFrame) {
  const OrganizedCloud cloud =
      to_organized_cloud(read_pcd(std::string(KINSIM_TEST_DATA_DIR) + "/office1.pcd"));
  expect_bands_match_pcl(cloud, 0.02f, 10.0f);
}

}  // namespace
