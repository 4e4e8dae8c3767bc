/// The measurements of `kinsim validate-real` on synthetic frames with known answers: the
/// dominant plane of an organized cloud, and band statistics of a residual with known sigma and
/// known correlation.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "harness/validation/real_frame_plane.hpp"
#include "harness/validation/real_validation.hpp"

namespace {

using kinsim::harness::BandComparison;
using kinsim::harness::BandStatistics;
using kinsim::harness::FrameComparison;
using kinsim::core::OrganizedCloud;

/// A QVGA grid (f = 290) whose pixel (u, v) holds depth(u, v) along its ray.
template <class Depth>
OrganizedCloud qvga_cloud(Depth depth) {
  OrganizedCloud c;
  c.width = 320, c.height = 240;
  c.intrinsics = {290.0, 290.0, 159.5, 119.5};
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      const float z = depth(u, v);
      c.points.emplace_back(float((u - 159.5) / 290.0) * z, float((v - 119.5) / 290.0) * z, z);
    }
  return c;
}

TEST(RealFramePlane, RecoversTheNormalAndOffsetOfAKnownPlane) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.1, -0.6, -1.0).normalized();
  const double d = 1.2;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.001);
  // A box at 0.7 m covers a quarter of the frame: the plane behind it must still win.
  const OrganizedCloud cloud = qvga_cloud([&](int u, int v) {
    if (u < 160 && v < 120) return 0.7f;
    const Eigen::Vector3d ray((u - 159.5) / 290.0, (v - 119.5) / 290.0, 1.0);
    return float(-d / n.dot(ray) + noise(rng));
  });
  const kinsim::harness::FramePlane fp = kinsim::harness::fit_dominant_plane(cloud, {});
  EXPECT_LT(std::acos(std::min(1.0, fp.plane.normal.dot(n))) * 180 / M_PI, 0.3);
  EXPECT_NEAR(fp.plane.offset, d, 0.002);
  EXPECT_GT(fp.mask_pixels, int(0.95 * 0.75 * 320 * 240));
  EXPECT_LT(fp.mask_pixels, int(0.75 * 320 * 240) + 400);  // not the box
  // Seeded: the same seed gives the same plane.
  const kinsim::harness::FramePlane again = kinsim::harness::fit_dominant_plane(cloud, {});
  EXPECT_EQ(again.plane.normal, fp.plane.normal);
  EXPECT_EQ(again.mask, fp.mask);
}

TEST(RealValidation, BandStatisticsOfAMovingAverageResidual) {
  // Along each row, r = sigma / sqrt(L) x (sum of L white samples): sigma as given, and the
  // autocorrelation at lag k is (L - k) / L below L, 0 beyond; rows are independent.
  constexpr int L = 8;
  constexpr double sigma = 0.002;
  std::mt19937 rng(5);
  std::normal_distribution<double> white(0.0, 1.0);
  std::vector<double> w(320 * 240 + L);
  for (double& x : w) x = white(rng);
  const OrganizedCloud cloud = qvga_cloud([&](int u, int v) {
    double sum = 0;
    for (int j = 0; j < L; ++j) sum += w[std::size_t(v) * 320 + u + j];
    return float(1.05 + sigma * sum / std::sqrt(double(L)));
  });
  std::vector<int> pixels(cloud.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = int(i);
  const BandStatistics s = kinsim::harness::measure_band(cloud, pixels, Eigen::Vector3d(0, 0, -1), {});
  EXPECT_NEAR(s.sigma, sigma, 0.05 * sigma);
  for (int k : {1, 2, 4, 6, 8, 16, 32})
    EXPECT_NEAR(s.acf_rows[k - 1], k < L ? double(L - k) / L : 0.0, 0.03) << "lag " << k;
  EXPECT_NEAR(s.acf_cols[0], 0.0, 0.03);
  // Smoother at larger radii: the normals' angle falls as the neighbourhood grows.
  EXPECT_GT(s.normal_angle[0], s.normal_angle[2]);
  EXPECT_GT(s.normal_angle[2], 0.0);
}

TEST(RealValidation, LevelSpacingOfQuantizedDepths) {
  std::vector<double> depths;
  for (int level = 0; level < 10; ++level)
    for (int k = 0; k < 30; ++k) depths.push_back(1.0 + 0.0025 * level);
  depths.push_back(1.0011);  // a level seen once does not count
  int levels = 0;
  EXPECT_NEAR(kinsim::harness::level_spacing(depths, 20, &levels), 0.0025, 1e-9);
  EXPECT_EQ(levels, 10);
}

TEST(RealValidation, IdenticalStatisticsPassWithZeroLoss) {
  BandStatistics s;
  s.count = 5000, s.sigma = 0.003, s.spacing = 0.002, s.levels = 9;
  s.normal_angle = {3.0, 2.0, 1.5};
  s.acf_rows.assign(kinsim::harness::kMaxLag, 0.5);
  s.acf_cols = s.acf_rows;
  FrameComparison f;
  f.bands.push_back(BandComparison{1.0, 1.1, s, s, 1.0, 1.0, true});
  f.verdicts = kinsim::harness::frame_verdicts(f.bands);
  EXPECT_TRUE(f.verdicts.passed());
  EXPECT_DOUBLE_EQ(kinsim::harness::real_frame_loss(f), 0.0);
  f.bands[0].sigma_ratio = 2.0;
  EXPECT_FALSE(kinsim::harness::frame_verdicts(f.bands).sigma);
  EXPECT_NEAR(kinsim::harness::real_frame_loss(f), std::log(2.0) * std::log(2.0), 1e-12);
}

}  // namespace
