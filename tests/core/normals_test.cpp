/// Exact and fast normals on analytic geometry, PCL's published bun0 value, the NaN rules and
/// thread-count independence.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

/// The unquantized synthetic frame: its wall and floor are exact planes.
OrganizedCloud exact_frame() {
  return kinsim::testing::synthetic_frame(640, 480, 1e-9);
}

double angle_deg(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::acos(std::clamp(double(a.normalized().dot(b.normalized())), -1.0, 1.0)) * 180 / M_PI;
}

TEST(Normals, Bun0WholeCloudMatchesPclTestValue) {
  /// PCL test/features/test_normal_estimation.cpp: xyz of bun0.pcd, k = 397, viewpoint 0.
  const PcdCloud bun = read_pcd(std::string(KINSIM_TEST_DATA_DIR) + "/bun0.pcd");
  ASSERT_EQ(bun.points.size(), 397u);
  const WholeCloudSearch search(bun.points);
  const NormalCloud n = estimate_normals(bun.points, search, 1.0f, Eigen::Vector3f::Zero());
  for (std::size_t i = 0; i < n.size(); ++i) {
    EXPECT_NEAR(n.normals[i].x(), -0.035592, 1e-4);
    EXPECT_NEAR(n.normals[i].y(), -0.369596, 1e-4);
    EXPECT_NEAR(n.normals[i].z(), -0.928511, 1e-4);
    EXPECT_NEAR(n.curvature[i], 0.0693136, 1e-4);
  }
}

TEST(Normals, PlanesAndSphereAreAnalytic) {
  const OrganizedCloud cloud = exact_frame();
  NormalOptions options;
  options.radius = 0.02f;
  const NormalCloud n = estimate_normals(cloud, options);
  const Eigen::Vector3f wall = -Eigen::Vector3f(0.3f, 0.0f, 1.0f).normalized();
  const Eigen::Vector3f floor(0, -1, 0), centre(0.15f, 0.05f, 1.2f);
  std::size_t on_wall = 0, on_floor = 0, on_sphere = 0;
  std::vector<double> sphere_err;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.valid(i) || !n.normals[i].allFinite()) continue;
    const Eigen::Vector3f& p = cloud.points[i];
    /// Points well inside one surface (away from the silhouettes and the wall-floor edge).
    const float wall_d =
        std::abs(-wall.dot(p) - 2.0f * Eigen::Vector3f(0.3f, 0, 1).normalized().z());
    const float sphere_d = (p - centre).norm() - 0.25f;
    if (std::abs(sphere_d) < 1e-4f && (p - centre).normalized().dot(-p.normalized()) > 0.5f) {
      sphere_err.push_back(angle_deg(n.normals[i], (p - centre).normalized()));
      ++on_sphere;
    } else if (wall_d < 1e-4f && p.y() < 0.35f && (p - centre).norm() > 0.3f) {
      EXPECT_LT(angle_deg(n.normals[i], wall), 0.1) << i;  /// float covariance at 2 m
      EXPECT_LT(n.curvature[i], 1e-6f);
      ++on_wall;
    } else if (std::abs(p.y() - 0.45f) < 1e-4f && p.z() < 1.4f && (p - centre).norm() > 0.3f) {
      EXPECT_LT(angle_deg(n.normals[i], floor), 0.1) << i;
      ++on_floor;
    }
  }
  EXPECT_GT(on_wall, 10000u);
  EXPECT_GT(on_floor, 10000u);
  ASSERT_GT(on_sphere, 10000u);
  std::sort(sphere_err.begin(), sphere_err.end());
  /// A cap of a 25 cm sphere seen at 2 cm radius: PCA is radial up to sampling asymmetry.
  EXPECT_LT(sphere_err[sphere_err.size() / 2], 0.5);
}

TEST(Normals, NaNRules) {
  OrganizedCloud cloud;
  cloud.width = 4;
  cloud.height = 2;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.points = {{0, 0, 1},       {0.001f, 0, 1},  {0, 0.001f, 1}, {nan, nan, nan},
                  {0.5f, 0.5f, 1}, {0.6f, 0.5f, 1}, {nan, 0, 1},    {0.002f, 0.001f, 1}};
  NormalOptions options;
  options.radius = 0.01f;
  const NormalCloud n = estimate_normals(cloud, options);
  for (int i : {0, 1, 2, 7}) {
    EXPECT_TRUE(n.normals[i].allFinite()) << i;
    EXPECT_NEAR(std::abs(n.normals[i].z()), 1.0f, 1e-5) << i;
    EXPECT_LT(n.normals[i].z(), 0.0f) << "not flipped towards the viewpoint at the origin";
  }
  /// Invalid points, and points with fewer than 3 neighbours (themselves included).
  for (int i : {3, 4, 5, 6}) {
    EXPECT_FALSE(n.normals[i].allFinite()) << i;
    EXPECT_TRUE(std::isnan(n.curvature[i])) << i;
  }
}

TEST(Normals, FlipsTowardsTheViewpoint) {
  OrganizedCloud cloud = exact_frame();
  cloud.viewpoint = Eigen::Vector3f(0, 0, 10);
  NormalOptions options;
  options.radius = 0.02f;
  const NormalCloud n = estimate_normals(cloud, options);
  for (std::size_t i = 0; i < cloud.size(); i += 97)
    if (n.normals[i].allFinite()) {
      EXPECT_GE((cloud.viewpoint - cloud.points[i]).dot(n.normals[i]), 0.0f);
    }
}

TEST(Normals, ResultsDoNotDependOnThreadCount) {
  const OrganizedCloud cloud = kinsim::testing::synthetic_frame();
  for (const NormalMethod method : {NormalMethod::kExact, NormalMethod::kFast}) {
    NormalOptions options;
    options.method = method;
    options.radius = 0.02f;
    options.threads = 1;
    const NormalCloud one = estimate_normals(cloud, options);
    options.threads = 2;
    const NormalCloud two = estimate_normals(cloud, options);
    options.threads = 5;
    const NormalCloud five = estimate_normals(cloud, options);
    ASSERT_EQ(0, std::memcmp(one.normals.data(), two.normals.data(), one.size() * 12));
    ASSERT_EQ(0, std::memcmp(one.normals.data(), five.normals.data(), one.size() * 12));
    ASSERT_EQ(0, std::memcmp(one.curvature.data(), five.curvature.data(), one.size() * 4));
  }
}

/// Angular error of the fast method against the exact one at `radius`: median and 95th
/// percentile over the points where both are defined.
std::pair<double, double> fast_vs_exact(const OrganizedCloud& cloud, const char* name,
                                        float radius) {
  NormalOptions options;
  options.radius = radius;
  const NormalCloud exact = estimate_normals(cloud, options);
  options.method = NormalMethod::kFast;
  const NormalCloud fast = estimate_normals(cloud, options);
  std::vector<double> err;
  std::size_t fast_defined = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    fast_defined += fast.normals[i].allFinite();
    if (exact.normals[i].allFinite() && fast.normals[i].allFinite())
      err.push_back(angle_deg(exact.normals[i], fast.normals[i]));
  }
  if (err.empty()) return {180.0, 180.0};
  std::sort(err.begin(), err.end());
  const double median = err[err.size() / 2], p95 = err[err.size() * 95 / 100];
  std::printf(
      "fast vs exact (r=%.0fcm) on %s: %zu points, median %.2f deg, 95th %.2f deg, "
      "fast defined at %zu of %zu valid\n",
      radius * 100, name, err.size(), median, p95, fast_defined, cloud.valid_count());
  return {median, p95};
}

TEST(FastNormals, CloseToExactOnSyntheticFrame) {
  const auto [median, p95] = fast_vs_exact(kinsim::testing::synthetic_frame(), "synthetic", 0.02f);
  EXPECT_LT(median, 2.0);
  EXPECT_LT(p95, 15.0);
}

TEST(FastNormals, CloseToExactOnTableScene) {
  /// Stereo frame at ~1 m with f ≈ 964: the 10-pixel window is ~1 cm wide, so r = 1 cm is the
  /// comparable exact neighbourhood.
  const OrganizedCloud cloud = to_organized_cloud(
      read_pcd(std::string(KINSIM_TEST_DATA_DIR) + "/table_scene_mug_stereo_textured.pcd"));
  const auto [median, p95] = fast_vs_exact(cloud, "table_scene", 0.01f);
  EXPECT_LT(median, 6.0);
  EXPECT_LT(p95, 25.0);
}

TEST(FastNormals, DefinedOnARealKinectFrame) {
  /// office1 is 4-6 m deep, where the Kinect's depth steps (~7 cm) exceed small radii: an exact
  /// r = 3 cm neighbourhood is one depth layer, so its normal is the viewing axis, while the
  /// 10-pixel window spans layers. The two are not comparable there (fast_vs_exact prints the
  /// figures); this checks the fast method's coverage and that its normals face the sensor.
  const OrganizedCloud cloud =
      to_organized_cloud(read_pcd(std::string(KINSIM_TEST_DATA_DIR) + "/office1.pcd"));
  fast_vs_exact(cloud, "office1", 0.05f);
  NormalOptions options;
  options.method = NormalMethod::kFast;
  const NormalCloud n = estimate_normals(cloud, options);
  std::size_t defined = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!n.normals[i].allFinite()) continue;
    ++defined;
    EXPECT_NEAR(n.normals[i].norm(), 1.0f, 1e-5f);
    EXPECT_GE((cloud.viewpoint - cloud.points[i]).dot(n.normals[i]), 0.0f);
  }
  EXPECT_GT(defined, cloud.valid_count() * 8 / 10);
}

TEST(FastNormals, BorderAndEdgesAreNaN) {
  const OrganizedCloud cloud = kinsim::testing::synthetic_frame();
  NormalOptions options;
  options.method = NormalMethod::kFast;
  const NormalCloud n = estimate_normals(cloud, options);
  for (int u = 0; u < cloud.width; ++u)
    for (int v : {0, 9, cloud.height - 10, cloud.height - 1})
      EXPECT_FALSE(n.normals[std::size_t(v) * cloud.width + u].allFinite());
  /// Invalid pixels stay NaN.
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (!cloud.valid(i)) {
      EXPECT_FALSE(n.normals[i].allFinite());
    }
}

}  // namespace
