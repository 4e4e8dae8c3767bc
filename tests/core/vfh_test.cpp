/// VFH and CVFH on analytic clusters: what each block holds, how the corrected mode differs
/// from the PCL-compatible one (f2/f3 binning and PCL's homogeneous-w viewpoint direction, and
/// nothing else), PCL's NaN rules, bad input, and thread-count independence.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/features/descriptors.hpp"
#include "core/features/vfh.hpp"
#include "core/io/pcd_cloud.hpp"

namespace {

using namespace kinsim::core;

constexpr int kF1 = 0, kF2 = 45, kF3 = 90, kF4 = 135, kVp = 180;

double block_sum(const VfhSignature& h, int start, int size) {
  return std::accumulate(h.begin() + start, h.begin() + start + size, 0.0);
}

std::vector<int> all_of(std::size_t n) {
  std::vector<int> indices(n);
  std::iota(indices.begin(), indices.end(), 0);
  return indices;
}

/// A spherical cap of radius 0.1 m around (0, 0, 1) facing the origin, normals outward
/// (towards the sensor), on a regular grid of directions.
struct Cap {
  std::vector<Eigen::Vector3f> points, normals;
  std::vector<float> curvature;
};

Cap sphere_cap(int n = 21, double half_angle = 1.0) {
  Cap cap;
  const Eigen::Vector3d centre(0, 0, 1.1);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double a = half_angle * (2.0 * i / (n - 1) - 1),
                   b = half_angle * (2.0 * j / (n - 1) - 1);
      const Eigen::Vector3d dir = Eigen::Vector3d(std::sin(a), std::sin(b), -1.0).normalized();
      cap.points.push_back((centre + 0.1 * dir).cast<float>());
      cap.normals.push_back(dir.cast<float>());
      cap.curvature.push_back(0.0f);
    }
  return cap;
}

TEST(Vfh, Bun0BlocksFollowPclsIncrements) {
  const PcdCloud bun = read_pcd(std::string(KINSIM_TEST_DATA_DIR) + "/bun0.pcd");
  const std::size_t n = bun.points.size();
  const VfhSignature h = compute_vfh(bun.points, bun.normals, all_of(n));
  /// 100/(N − 1) per point in the pair blocks although there are N points (every bun0 pair
  /// yields features), 100/N in the viewpoint block; no size component by default.
  for (const int start : {kF1, kF2, kF3})
    EXPECT_NEAR(block_sum(h, start, 45), 100.0 * n / (n - 1), 1e-3) << start;
  EXPECT_EQ(block_sum(h, kF4, 45), 0.0);
  EXPECT_NEAR(block_sum(h, kVp, 128), 100.0, 1e-3);
  /// PCL's f1 formula on the cosines f2, f3 ∈ [−1, 1] reaches bins 15..29 only.
  for (const int start : {kF2, kF3})
    for (int b = 0; b < 45; ++b)
      if (b < 15 || b > 29) {
        EXPECT_EQ(h[start + b], 0.0f) << start << " bin " << b;
      }
}

TEST(Vfh, CorrectedModeRebinsF2F3AndUsesAUnitViewDirection) {
  const Cap cap = sphere_cap();
  const std::vector<int> indices = all_of(cap.points.size());
  VfhOptions options;
  const VfhSignature pcl = compute_vfh(cap.points, cap.normals, indices, options);
  options.mode = VfhMode::kCorrected;
  const VfhSignature fixed = compute_vfh(cap.points, cap.normals, indices, options);

  /// f1 and f4 are untouched.
  for (int b = 0; b < 45; ++b) EXPECT_EQ(pcl[kF1 + b], fixed[kF1 + b]) << b;
  for (int b = 0; b < 45; ++b) EXPECT_EQ(pcl[kF4 + b], fixed[kF4 + b]) << b;

  /// f2, f3: the same pair features binned over [−1, 1], recomputed here from the centroid
  /// and the mean normal.
  /// Float sums in order, as PCL forms them, so the features are the ones binned.
  Eigen::Vector3f c(0, 0, 0), nbar(0, 0, 0);
  for (std::size_t i = 0; i < indices.size(); ++i) {
    c += cap.points[i];
    nbar += cap.normals[i];
  }
  c /= float(indices.size());
  nbar /= float(indices.size());
  std::array<double, 45> f2{}, f3{};
  std::array<double, 128> vp{};
  const double incr = 100.0 / (indices.size() - 1);
  const Eigen::Vector3d view = (-c.cast<double>()).normalized();
  for (std::size_t i = 0; i < indices.size(); ++i) {
    float a, b, cc, d;
    ASSERT_TRUE(pair_features(c, nbar, cap.points[i], cap.normals[i], a, b, cc, d));
    f2[std::min(44, int(std::floor(45 * (b + 1.0) / 2)))] += incr;
    f3[std::min(44, int(std::floor(45 * (cc + 1.0) / 2)))] += incr;
    const double alpha = (cap.normals[i].cast<double>().dot(view) + 1) / 2;
    vp[std::min(127, int(std::floor(128 * alpha)))] += 100.0 / indices.size();
  }
  for (int b = 0; b < 45; ++b) {
    EXPECT_NEAR(fixed[kF2 + b], f2[b], 1e-3) << b;
    EXPECT_NEAR(fixed[kF3 + b], f3[b], 1e-3) << b;
  }
  /// Corrected: the viewpoint component of unit vectors. The cap faces the sensor, so most
  /// normals are within 1 rad of the view direction: α ≥ (cos 1 + 1)/2 → bin ≥ 98.
  for (int b = 0; b < 128; ++b) EXPECT_NEAR(fixed[kVp + b], vp[b], 1e-3) << b;
  EXPECT_GT(block_sum(fixed, kVp + 98, 30), 99.0);
  /// PCL's direction carries w = −1, so its xyz has length 1/sqrt(1 + |c|²) ≈ 0.7 (|c| ≈ 1)
  /// and α ≤ (0.7 + 1)/2 never reaches the top bins.
  EXPECT_EQ(block_sum(pcl, kVp + 110, 18), 0.0);
  EXPECT_NEAR(block_sum(pcl, kVp, 128), 100.0, 1e-3);
}

TEST(Vfh, ModesAgreeOnTheViewpointWithAGivenCentroid) {
  /// PCL's given centroid has w = 0: its viewing direction and distance scale are right.
  const Cap cap = sphere_cap();
  const std::vector<int> indices = all_of(cap.points.size());
  VfhOptions options;
  options.centroid = Eigen::Vector3f(0.01f, 0.0f, 1.02f);
  options.normalize_distances = options.size_component = true;
  const VfhSignature pcl = compute_vfh(cap.points, cap.normals, indices, options);
  options.mode = VfhMode::kCorrected;
  const VfhSignature fixed = compute_vfh(cap.points, cap.normals, indices, options);
  for (const int b : {kF1, kF4})
    for (int k = 0; k < 45; ++k) EXPECT_EQ(pcl[b + k], fixed[b + k]) << b + k;
  for (int k = 0; k < 128; ++k) EXPECT_EQ(pcl[kVp + k], fixed[kVp + k]) << k;
  /// Normalized distances: the farthest point lands in the last size bin.
  EXPECT_GT(fixed[kF4 + 44], 0.0f);
}

TEST(Vfh, PlaneFacingTheSensorShowsPclsViewDirectionQuirk) {
  /// A plane z = 1 with normals (0, 0, −1): the view direction of the centroid (0, 0, 1) is
  /// (0, 0, −1) and every α is 1 (last bin). PCL normalizes (0, 0, −1, −1): α = (1/√2 + 1)/2,
  /// bin ⌊128 · 0.8536⌋ = 109.
  std::vector<Eigen::Vector3f> points, normals;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j) {
      points.emplace_back(0.01f * i, 0.01f * j, 1.0f);
      normals.emplace_back(0.0f, 0.0f, -1.0f);
    }
  const std::vector<int> indices = all_of(points.size());
  VfhOptions options;
  const VfhSignature pcl = compute_vfh(points, normals, indices, options);
  options.mode = VfhMode::kCorrected;
  const VfhSignature fixed = compute_vfh(points, normals, indices, options);
  EXPECT_NEAR(pcl[kVp + 109], 100.0f, 1e-4);
  EXPECT_NEAR(fixed[kVp + 127], 100.0f, 1e-4);
  /// In-plane pairs: f2 = f3 = 0, bin 22 with either formula.
  for (const VfhSignature* h : {&pcl, &fixed})
    for (const int start : {kF2, kF3}) {
      EXPECT_GT((*h)[start + 22], 99.9f);
      EXPECT_EQ((*h)[start + 22], block_sum(*h, start, 45));
    }
}

TEST(Vfh, NaNNormalsFollowPcl) {
  /// What PCL 1.13's VFHEstimation gives for three points, one with a NaN normal: the mean
  /// normal skips it; its pair features f1 and f2 are NaN (bin 0), f3 reads only the mean
  /// normal; its viewpoint angle is NaN, which PCL's size_t conversion sends to the last bin.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> points = {{0, 0, 1}, {0.01f, 0, 1}, {0, 0.01f, 1}};
  const std::vector<Eigen::Vector3f> normals = {{0, 0, -1}, {0, 0, -1}, {nan, nan, nan}};
  const VfhSignature h = compute_vfh(points, normals, {0, 1, 2});
  for (int b = 0; b < 308; ++b) {
    float expected = 0.0f;
    if (b == 0 || b == 45) expected = 50.0f;
    if (b == 22 || b == 67) expected = 100.0f;
    if (b == 112) expected = 150.0f;
    if (b == 289) expected = 200.0f / 3;
    if (b == 307) expected = 100.0f / 3;
    EXPECT_NEAR(h[b], expected, 1e-4) << b;
  }
}

TEST(Vfh, RejectsBadClusters) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> points = {{0, 0, 1}, {0.01f, 0, 1}, {nan, nan, nan}};
  const std::vector<Eigen::Vector3f> normals(3, Eigen::Vector3f(0, 0, -1));
  const std::vector<float> curvature(3, 0.0f);
  EXPECT_THROW(compute_vfh(points, normals, {0}), std::invalid_argument);
  EXPECT_THROW(compute_vfh(points, normals, {0, 3}), std::invalid_argument);
  EXPECT_THROW(compute_vfh(points, normals, {0, -1}), std::invalid_argument);
  EXPECT_THROW(compute_vfh(points, normals, {0, 2}), std::invalid_argument);
  EXPECT_THROW(compute_vfh(points, {normals[0]}, {0, 1}), std::invalid_argument);
  EXPECT_THROW(compute_cvfh(points, normals, {0.0f}, {0, 1}), std::invalid_argument);
  EXPECT_THROW(compute_cvfh(points, normals, curvature, {1}), std::invalid_argument);
  EXPECT_NO_THROW(compute_cvfh(points, normals, curvature, {0, 1}));
  EXPECT_EQ(parse_vfh_mode("corrected"), VfhMode::kCorrected);
  EXPECT_EQ(parse_vfh_mode("pcl-compatible"), VfhMode::kPclCompatible);
  EXPECT_FALSE(parse_vfh_mode("pcl"));
}

/// Two faces of a box meeting at a right angle, 5 mm grid, seen from the origin, with their
/// true normals (flat: curvature 0) except along the shared edge (high curvature).
Cap box_corner() {
  Cap c;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) {
      const float u = 0.005f * i, v = 0.005f * j - 0.07f;
      c.points.emplace_back(-0.15f + u, v, 1.0f);  /// front face z = 1, normal −z
      c.normals.emplace_back(0.0f, 0.0f, -1.0f);
      c.curvature.push_back(i == 29 ? 0.1f : 0.0f);
      if (i == 0) continue;
      c.points.emplace_back(0.0f + 0.0001f, v, 1.0f + u);  /// side face x = 0, normal −x
      c.normals.emplace_back(-1.0f, 0.0f, 0.0f);
      c.curvature.push_back(i == 1 ? 0.1f : 0.0f);
    }
  return c;
}

TEST(Cvfh, BoxCornerGivesOneSignaturePerFace) {
  const Cap c = box_corner();
  const std::vector<int> indices = all_of(c.points.size());
  CvfhOptions options;
  options.normal_radius = 0.012f;
  const CvfhResult r = compute_cvfh(c.points, c.normals, c.curvature, indices, options);
  ASSERT_EQ(r.signatures.size(), 2u);
  ASSERT_EQ(r.regions.size(), 2u);
  /// The recomputed normals of each face are its plane's normal (flipped to the origin).
  EXPECT_NEAR(r.regions[0].normal.z(), -1.0f, 1e-4);
  EXPECT_NEAR(r.regions[1].normal.x(), -1.0f, 1e-4);
  const std::size_t n = indices.size();
  for (const VfhSignature& h : r.signatures) {
    /// Raw counts: every point but none (the centroids lie on no point) pairs; the size
    /// component is on and the viewpoint component counts every point.
    EXPECT_NEAR(block_sum(h, kF1, 45), double(n), 1e-3);
    EXPECT_NEAR(block_sum(h, kF4, 45), double(n), 1e-3);
    EXPECT_NEAR(block_sum(h, kVp, 128), double(n), 1e-3);
  }
  /// The two faces see the cluster differently.
  EXPECT_NE(r.signatures[0], r.signatures[1]);

  /// Corrected: the same two faces (exact search, every link), f1 and f4 as in PCL's mode.
  options.mode = VfhMode::kCorrected;
  const CvfhResult fixed = compute_cvfh(c.points, c.normals, c.curvature, indices, options);
  ASSERT_EQ(fixed.regions.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(fixed.regions[k].indices, r.regions[k].indices) << k;
    for (const int start : {kF1, kF4})
      for (int b = 0; b < 45; ++b)
        EXPECT_NEAR(fixed.signatures[k][start + b], r.signatures[k][start + b], 1e-6) << k;
  }
}

TEST(Cvfh, WithoutAStableRegionDescribesTheWholeCluster) {
  Cap c = box_corner();
  /// A far point outside the cluster: PCL's fallback centres on the whole cloud.
  c.points.emplace_back(1.0f, 1.0f, 3.0f);
  c.normals.emplace_back(0.0f, 0.0f, -1.0f);
  c.curvature.push_back(0.0f);
  const std::vector<int> cluster = all_of(c.points.size() - 1);
  CvfhOptions options;
  options.min_points = c.points.size();
  const CvfhResult pcl = compute_cvfh(c.points, c.normals, c.curvature, cluster, options);
  ASSERT_EQ(pcl.signatures.size(), 1u);
  EXPECT_TRUE(pcl.regions.empty());
  options.mode = VfhMode::kCorrected;
  const CvfhResult fixed = compute_cvfh(c.points, c.normals, c.curvature, cluster, options);
  ASSERT_EQ(fixed.signatures.size(), 1u);
  /// The corrected mode centres on the cluster: the same as a plain VFH with that centroid.
  VfhOptions vfh;
  vfh.mode = VfhMode::kCorrected;
  vfh.normalize_bins = false;
  vfh.normalize_distances = vfh.size_component = true;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  for (const int i : cluster) centroid += c.points[i];
  vfh.centroid = centroid / float(cluster.size());
  const VfhSignature expected = compute_vfh(c.points, c.normals, cluster, vfh);
  EXPECT_EQ(fixed.signatures[0], expected);
  EXPECT_NE(pcl.signatures[0], fixed.signatures[0]);
}

TEST(Cvfh, ResultsDoNotDependOnThreadCount) {
  const Cap c = box_corner();
  const std::vector<int> indices = all_of(c.points.size());
  CvfhOptions options;
  options.threads = 1;
  const CvfhResult one = compute_cvfh(c.points, c.normals, c.curvature, indices, options);
  for (const int threads : {2, 5}) {
    options.threads = threads;
    const CvfhResult r = compute_cvfh(c.points, c.normals, c.curvature, indices, options);
    ASSERT_EQ(r.signatures.size(), one.signatures.size());
    EXPECT_EQ(0, std::memcmp(r.signatures.data(), one.signatures.data(),
                             one.signatures.size() * sizeof(VfhSignature)));
  }
}

}  // namespace
