/// The descriptors' neighbourhood finder against OrganizedWindowSearch::radius_search: the same
/// points and squared distances to the bit, the geometry of those points, and after
/// sort_pcl_order the same order; other searches pass through unchanged.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/features/neighbourhood.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/search/organized_search.hpp"
#include "tests/core/synthetic_cloud.hpp"

namespace {

using namespace kinsim::core;

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(NeighbourhoodFinder, WindowScanEqualsRadiusSearch) {
  const OrganizedCloud cloud = kinsim::testing::synthetic_frame(320, 240);
  const OrganizedWindowSearch search(cloud);
  const NormalCloud normals =
      estimate_normals(cloud.points, search, 0.02f, cloud.viewpoint, /*threads=*/1);
  const DescriptorInput in{cloud.points, normals.normals, search};
  const detail::NeighbourhoodFinder finder(in);
  detail::Neighbourhood nb;
  std::vector<int> indices;
  std::vector<float> d2;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < cloud.size(); i += 53) {
    if (!cloud.valid(i)) continue;
    for (const float r : {0.01f, 0.03f}) {
      search.radius_search(i, r, indices, d2);
      finder.find(i, r, nb);
      finder.gather_geometry(nb);
      ASSERT_EQ(nb.size(), indices.size());
      EXPECT_FALSE(nb.pcl_order);
      for (std::size_t k = 0; k < nb.size(); ++k) {
        const int j = nb.index[k];
        EXPECT_EQ(nb.x[k], cloud.points[j].x());
        EXPECT_EQ(nb.z[k], cloud.points[j].z());
        EXPECT_EQ(nb.ny[k], normals.normals[j].y());
      }
      /// The scan is row-major: increasing indices.
      EXPECT_TRUE(std::is_sorted(nb.index.begin(), nb.index.end()));
      detail::NeighbourhoodFinder::sort_pcl_order(nb);
      EXPECT_EQ(nb.index, indices) << i;
      EXPECT_TRUE(same_bits(nb.sqr_distance, d2)) << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000u);
}

TEST(NeighbourhoodFinder, OtherSearchesAreAskedDirectly) {
  const std::vector<Eigen::Vector3f> points = {
      {0, 0, 1}, {0.01f, 0, 1}, {0, 0.005f, 1}, {0.2f, 0, 1}, {0.003f, 0.003f, 1}};
  const std::vector<Eigen::Vector3f> normals(points.size(), Eigen::Vector3f(0, 0, -1));
  const BruteForceSearch search(points);
  const DescriptorInput in{points, normals, search};
  const detail::NeighbourhoodFinder finder(in);
  detail::Neighbourhood nb;
  finder.find(0, 0.05f, nb);
  std::vector<int> indices;
  std::vector<float> d2;
  search.radius_search(0, 0.05f, indices, d2);
  EXPECT_TRUE(nb.pcl_order);
  EXPECT_EQ(nb.index, indices);
  EXPECT_TRUE(same_bits(nb.sqr_distance, d2));
  EXPECT_EQ(nb.index, (std::vector<int>{0, 4, 2, 1}));
}

}  // namespace
