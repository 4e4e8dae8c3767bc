/// PFH and FPFH against the values PCL's test/features/test_pfh_estimation.cpp asserts on
/// bun0.pcd (the file's normals, k = 397: the whole cloud is every neighbourhood), the NaN and
/// empty-neighbourhood rules, and thread-count independence.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "core/features/descriptors.hpp"
#include "core/io/pcd_cloud.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/search/organized_search.hpp"
#include "tests/core/synthetic_cloud.hpp"

namespace {

using namespace kinsim::core;

/// Every point is every point's neighbour, nearest first: PCL's k-search with k = cloud size.
class WholeCloudSearch final : public RadiusSearch {
 public:
  explicit WholeCloudSearch(const std::vector<Eigen::Vector3f>& points) : points_(points) {}
  void radius_search(std::size_t i, float, std::vector<int>& indices,
                     std::vector<float>& sqr_distances) const override {
    std::vector<std::pair<float, int>> all;
    for (std::size_t j = 0; j < points_.size(); ++j)
      all.emplace_back((points_[j] - points_[i]).squaredNorm(), int(j));
    std::sort(all.begin(), all.end());
    indices.clear();
    sqr_distances.clear();
    for (const auto& [d, j] : all) indices.push_back(j), sqr_distances.push_back(d);
  }

 private:
  const std::vector<Eigen::Vector3f>& points_;
};

PcdCloud bun0() {
  PcdCloud bun = read_pcd(std::string(KINSIM_TEST_DATA_DIR) + "/bun0.pcd");
  EXPECT_EQ(bun.points.size(), 397u);
  EXPECT_EQ(bun.normals.size(), 397u);
  return bun;
}

std::vector<int> all_indices(std::size_t n) {
  std::vector<int> indices(n);
  for (std::size_t i = 0; i < n; ++i) indices[i] = int(i);
  return indices;
}

TEST(Descriptors, Bun0PairFeaturesMatchPclTestValues) {
  const PcdCloud bun = bun0();
  float f1, f2, f3, f4;
  ASSERT_TRUE(pair_features(bun.points[0], bun.normals[0], bun.points[12], bun.normals[12], f1, f2,
                            f3, f4));
  EXPECT_NEAR(f1, -0.072575, 1e-4);
  EXPECT_NEAR(f2, -0.040221, 1e-4);
  EXPECT_NEAR(f3, 0.068133, 1e-4);
  EXPECT_NEAR(f4, 0.006130, 1e-4);
}

TEST(Descriptors, Bun0PfhMatchesPclTestValues) {
  const PcdCloud bun = bun0();
  const WholeCloudSearch search(bun.points);
  const DescriptorInput in{bun.points, bun.normals, search};
  /// PCL computes every point with k = 397 and asserts the same bins for each: the pair
  /// features do not depend on which point of a pair comes first, only the pair order does.
  const auto pfh = compute_pfh(in, all_indices(bun.points.size()), 1.0f);
  const double expected[9] = {0.156477,  0.539396, 0.410907, 0.184465, 0.115767,
                              0.0572475, 0.206092, 0.339667, 0.265883};
  for (std::size_t i = 0; i < pfh.size(); ++i) {
    for (int b = 0; b < 9; ++b) EXPECT_NEAR(pfh[i][b], expected[b], 1e-4) << i << " bin " << b;
    double sum = 0;
    for (const float v : pfh[i]) sum += v;
    EXPECT_NEAR(sum, 100.0, 1e-2) << i;
  }
}

TEST(Descriptors, Bun0FpfhMatchesPclTestValues) {
  const PcdCloud bun = bun0();
  const WholeCloudSearch search(bun.points);
  const DescriptorInput in{bun.points, bun.normals, search};
  const auto fpfh = compute_fpfh(in, {0}, 1.0f);
  ASSERT_EQ(fpfh.size(), 1u);
  const double f1[11] = {1.58591, 1.68365, 6.71,    23.0717, 33.3844, 20.4002,
                         7.31067, 1.02635, 0.48591, 1.47069, 2.87061};
  for (int b = 0; b < 11; ++b) EXPECT_NEAR(fpfh[0][b], f1[b], 1e-2) << "f1 bin " << b;
  const double f2[3] = {1.78321, 4.30795, 7.05514}, f3[3] = {0.56984, 3.29826, 5.28156};
  for (int b = 0; b < 3; ++b) {
    EXPECT_NEAR(fpfh[0][11 + b], f2[b], 1e-2) << "f2 bin " << b;
    EXPECT_NEAR(fpfh[0][22 + b], f3[b], 1e-2) << "f3 bin " << b;
  }
  for (int f = 0; f < 3; ++f) {
    double sum = 0;
    for (int b = 0; b < 11; ++b) sum += fpfh[0][f * 11 + b];
    EXPECT_NEAR(sum, 100.0, 1e-3) << "block " << f;
  }
}

TEST(Descriptors, PairFeaturesRejectDegeneratePairs) {
  const Eigen::Vector3f p(0, 0, 1), n(0, 0, -1);
  float f1, f2, f3, f4;
  EXPECT_FALSE(pair_features(p, n, p, n, f1, f2, f3, f4));  /// coincident points
  EXPECT_FALSE(pair_features(p, n, p + Eigen::Vector3f(0, 0, 0.01f), n, f1, f2, f3, f4));
  EXPECT_EQ(f1, 0.0f);
  EXPECT_EQ(f4, 0.0f);
}

TEST(Descriptors, NaNAndEmptyNeighbourhoodRules) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> points = {
      {0, 0, 1}, {0.01f, 0, 1}, {0, 0.01f, 1.001f}, {nan, nan, nan}, {1, 1, 1}};
  const std::vector<Eigen::Vector3f> normals(points.size(), Eigen::Vector3f(0, 0, -1));
  const BruteForceSearch search(points);
  const DescriptorInput in{points, normals, search};
  const auto pfh = compute_pfh(in, {0, 3, 4}, 0.05f);
  const auto fpfh = compute_fpfh(in, {0, 3, 4}, 0.05f);
  /// A finite point with neighbours: a histogram summing to 100 (PFH: 3 pairs, all valid).
  double sum = 0;
  for (const float v : pfh[0]) sum += v;
  EXPECT_NEAR(sum, 100.0, 1e-3);
  for (int f = 0; f < 3; ++f) {
    double block = 0;
    for (int b = 0; b < 11; ++b) block += fpfh[0][f * 11 + b];
    EXPECT_NEAR(block, 100.0, 1e-3);
  }
  /// An invalid point has no neighbourhood: NaN, as PCL.
  for (const float v : pfh[1]) EXPECT_TRUE(std::isnan(v));
  for (const float v : fpfh[1]) EXPECT_TRUE(std::isnan(v));
  /// A point alone in its neighbourhood: no pair, no weighted neighbour, all zero.
  for (const float v : pfh[2]) EXPECT_EQ(v, 0.0f);
  for (const float v : fpfh[2]) EXPECT_EQ(v, 0.0f);
  EXPECT_THROW(compute_pfh(in, {5}, 0.05f), std::out_of_range);
  EXPECT_THROW(compute_fpfh(in, {-1}, 0.05f), std::out_of_range);
}

TEST(Descriptors, NaNNormalsLandInBinZeroAsInPcl) {
  /// A neighbour without a normal still pairs: its NaN features fall into bin 0 of every
  /// feature, where PCL's conversion of NaN to int ends up after clamping.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> points = {{0, 0, 1}, {0.01f, 0, 1}, {0, 0.01f, 1}};
  const std::vector<Eigen::Vector3f> normals = {{0, 0, -1}, {0, 0, -1}, {nan, nan, nan}};
  const BruteForceSearch search(points);
  const DescriptorInput in{points, normals, search};
  const auto pfh = compute_pfh(in, {0}, 0.05f);
  /// Three pairs: two with the NaN normal, one flat pair (f1 = f2 = f3 = 0: bins 2, 2, 2).
  EXPECT_NEAR(pfh[0][0], 200.0f / 3, 1e-4);
  EXPECT_NEAR(pfh[0][2 + 5 * 2 + 25 * 2], 100.0f / 3, 1e-4);
  const auto fpfh = compute_fpfh(in, {2}, 0.05f);
  /// Point 2's neighbours each see a flat pair (bin 5 of 11 for all three features) and a pair
  /// with the NaN normal as the target: its f1 and f2 are NaN (bin 0), but f3 = n1·d/|d| = 0
  /// only reads the source normal.
  for (int f = 0; f < 2; ++f) {
    EXPECT_NEAR(fpfh[0][f * 11], 50.0f, 1e-4) << f;
    EXPECT_NEAR(fpfh[0][f * 11 + 5], 50.0f, 1e-4) << f;
  }
  EXPECT_NEAR(fpfh[0][22 + 5], 100.0f, 1e-4);
}

/// A small frame with its 2 cm normals, and every step-th point as a query. With the radii below
/// neighbourhoods hold a few hundred points: PFH is quadratic in the neighbourhood size.
struct SmallFrame {
  explicit SmallFrame(int step)
      : cloud(kinsim::testing::synthetic_frame(160, 120)),
        search(cloud),
        normals(estimate_normals(cloud.points, search, 0.02f, cloud.viewpoint, /*threads=*/1)),
        in{cloud.points, normals.normals, search} {
    for (int i = 0; i < int(cloud.size()); i += step) queries.push_back(i);
  }
  const OrganizedCloud cloud;
  const OrganizedWindowSearch search;
  const NormalCloud normals;
  const DescriptorInput in;
  std::vector<int> queries;
};

TEST(Descriptors, ResultsDoNotDependOnThreadCount) {
  const SmallFrame frame(97);
  const DescriptorInput& in = frame.in;
  const std::vector<int>& queries = frame.queries;
  const auto pfh1 = compute_pfh(in, queries, 0.015f, 1);
  const auto fpfh1 = compute_fpfh(in, queries, 0.02f, 1);
  for (const int threads : {2, 5}) {
    const auto pfh = compute_pfh(in, queries, 0.015f, threads);
    const auto fpfh = compute_fpfh(in, queries, 0.02f, threads);
    EXPECT_EQ(0, std::memcmp(pfh.data(), pfh1.data(), pfh.size() * sizeof(PfhSignature)));
    EXPECT_EQ(0, std::memcmp(fpfh.data(), fpfh1.data(), fpfh.size() * sizeof(FpfhSignature)));
  }
}

TEST(Descriptors, ProgressRisesToTheWholeAndChangesNothing) {
  const SmallFrame frame(13);
  const DescriptorInput& in = frame.in;
  const std::vector<int>& queries = frame.queries;
  for (const bool fpfh : {false, true}) {
    std::vector<std::size_t> seen;
    std::size_t whole = 0;
    const DescriptorProgress report = [&](std::size_t done, std::size_t total) {
      seen.push_back(done);
      whole = total;
    };
    if (fpfh) {
      const auto with = compute_fpfh(in, queries, 0.02f, 2, report);
      const auto without = compute_fpfh(in, queries, 0.02f, 2);
      EXPECT_EQ(0, std::memcmp(with.data(), without.data(), with.size() * sizeof(FpfhSignature)));
      EXPECT_GT(whole, queries.size()) << "the SPFHs of the neighbours count too";
    } else {
      const auto with = compute_pfh(in, queries, 0.015f, 2, report);
      const auto without = compute_pfh(in, queries, 0.015f, 2);
      EXPECT_EQ(0, std::memcmp(with.data(), without.data(), with.size() * sizeof(PfhSignature)));
      EXPECT_EQ(whole, queries.size());
    }
    ASSERT_FALSE(seen.empty());
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_EQ(seen.back(), whole) << "the last report is the whole";
  }
}

}  // namespace
