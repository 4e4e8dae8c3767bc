/// The vectorized pair kernel against the scalar path (pair_features, PCL's bin formulas) on
/// pairs that stress each of its shortcuts: noisy surfaces, exactly planar patches (equal or
/// nearly equal cosines), quantized depth, opposite normals (f1 at ±π), coincident points,
/// lines along a normal, missing normals. After settle_special_codes and the exact path for
/// what remains, every pair must have the scalar path's bins.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "core/features/pair_bins.hpp"

namespace {

using namespace kinsim::core::detail;

struct Cloud {
  std::vector<float> x, y, z, nx, ny, nz;
  void add(const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
    x.push_back(p.x()), y.push_back(p.y()), z.push_back(p.z());
    nx.push_back(n.x()), ny.push_back(n.y()), nz.push_back(n.z());
  }
  std::size_t size() const { return x.size(); }
  Eigen::Vector3f p(std::size_t i) const { return {x[i], y[i], z[i]}; }
  Eigen::Vector3f n(std::size_t i) const { return {nx[i], ny[i], nz[i]}; }
  PairTargets targets() const {
    return {x.data(), y.data(), z.data(), nx.data(), ny.data(), nz.data()};
  }
  PairSource source(std::size_t i) const { return {x[i], y[i], z[i], nx[i], ny[i], nz[i]}; }
};

std::int32_t exact_code(PairHistogram h, const Eigen::Vector3f& p1, const Eigen::Vector3f& n1,
                        const Eigen::Vector3f& p2, const Eigen::Vector3f& n2) {
  int bins[3];
  return exact_pair_bins(p1, n1, p2, n2, subdivisions(h), bins) ? plain_code(h, bins) : kNoFeature;
}

/// Every point of `cloud` as the source against all points; `special_share`: the share of pairs
/// that needed more than the vectorized pass.
void expect_kernel_equals_scalar_path(const Cloud& cloud, const char* what,
                                      double* special_share = nullptr) {
  std::size_t special_pairs = 0, pairs = 0;
  std::vector<std::int32_t> codes(cloud.size());
  std::vector<std::uint32_t> special;
  for (const PairHistogram h : {PairHistogram::kPfh, PairHistogram::kFpfh})
    for (const bool source_first : {true, false})
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        pair_bin_codes(h, cloud.source(i), cloud.targets(), cloud.size(), source_first,
                       codes.data());
        special.clear();
        for (std::size_t j = 0; j < cloud.size(); ++j)
          if (is_special(codes[j])) special.push_back(std::uint32_t(j));
        settle_special_codes(h, cloud.source(i), cloud.targets(), cloud.size(), special.data(),
                             special.size(), codes.data());
        pairs += cloud.size();
        special_pairs += special.size();
        for (std::size_t j = 0; j < cloud.size(); ++j) {
          const std::int32_t forward =
              exact_code(h, cloud.p(i), cloud.n(i), cloud.p(j), cloud.n(j));
          if (codes[j] == kNeedsExactPath) continue;  /// the caller runs exactly that
          ASSERT_FALSE(is_special(codes[j]) && codes[j] != kNoFeature) << what;
          ASSERT_EQ(codes[j], forward) << what << ": pair " << i << ", " << j;
          /// Without PCL's order, a settled code must hold whichever point PCL puts first.
          if (!source_first) {
            ASSERT_EQ(codes[j], exact_code(h, cloud.p(j), cloud.n(j), cloud.p(i), cloud.n(i)))
                << what << ": pair " << j << ", " << i;
          }
        }
      }
  if (special_share) *special_share = double(special_pairs) / double(pairs);
}

Eigen::Vector3f unit(Eigen::Vector3f v) {
  return v / v.norm();
}

TEST(PairBins, NoisySurfaceMatchesTheScalarPathAndRarelyLeavesTheFastPath) {
  std::mt19937 rng(1);
  std::normal_distribution<float> g(0.0f, 1.0f);
  Cloud cloud;
  for (int i = 0; i < 300; ++i)
    cloud.add({0.02f * g(rng), 0.02f * g(rng), 1.0f + 0.003f * g(rng)},
              unit({0.2f * g(rng), 0.2f * g(rng), -1.0f}));
  double special = 1.0;
  expect_kernel_equals_scalar_path(cloud, "noisy", &special);
  EXPECT_LT(special, 0.01);
}

TEST(PairBins, ExactlyPlanarPatchMatchesTheScalarPath) {
  /// Equal normals and in-plane lines: both cosines are 0 (ties), or a few ulps apart.
  Cloud flat, tilted;
  for (int u = 0; u < 15; ++u)
    for (int v = 0; v < 15; ++v) {
      flat.add({0.002f * u, 0.002f * v, 1.5f}, {0, 0, -1});
      const Eigen::Vector3f n = unit({0.3f, -0.1f, -1.0f});
      const Eigen::Vector3f p(0.002f * u, 0.002f * v, 0.0f);
      tilted.add({p.x(), p.y(), 1.2f - (n.x() * p.x() + n.y() * p.y()) / n.z()}, n);
    }
  expect_kernel_equals_scalar_path(flat, "flat");
  expect_kernel_equals_scalar_path(tilted, "tilted");
}

TEST(PairBins, QuantizedDepthAndSpecialConfigurationsMatchTheScalarPath) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::mt19937 rng(2);
  std::normal_distribution<float> g(0.0f, 1.0f);
  Cloud cloud;
  for (int i = 0; i < 120; ++i) {
    const float x = 0.015f * g(rng), y = 0.015f * g(rng);
    const float z = std::round((1.0f + 0.3f * x) / 0.001f) * 0.001f;
    cloud.add({x, y, z}, unit({0.3f + 0.05f * g(rng), 0.0f, -1.0f}));
  }
  cloud.add({0.0f, 0.0f, 1.0f}, {0, 0, -1});
  cloud.add({0.0f, 0.0f, 1.0f}, {0, 0, -1});   /// coincident with the previous point
  cloud.add({0.0f, 0.0f, 1.01f}, {0, 0, -1});  /// on the normal's line: no feature
  cloud.add({0.01f, 0.0f, 1.0f}, {0, 0, 1});   /// opposite normal: f1 at ±π
  cloud.add({0.0f, 0.01f, 1.0f}, {0, 0, 1});
  cloud.add({0.01f, 0.01f, 1.0f}, {nan, nan, nan});  /// no normal
  cloud.add({0.005f, 0.0f, 1.0f}, unit({0.0f, 1.0f, -1.0f}));
  expect_kernel_equals_scalar_path(cloud, "quantized");
}

TEST(PairBins, NearlyEqualCosinesMatchTheScalarPath) {
  /// A normal turned about the connecting line keeps its cosine with it, here moved by a few
  /// ulps, so PCL's two acos values tie or differ by an ulp, and the two frames disagree
  /// (f3 = ±a): only PCL's own comparison decides these pairs.
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> angle(0.2f, 2.5f), cosine(-0.95f, 0.95f);
  std::uniform_real_distribution<float> nudge(-3e-7f, 3e-7f);
  Cloud cloud;
  const Eigen::Vector3f d(0.01f, 0.0f, 0.0f);
  for (int k = 0; k < 150; ++k) {
    const float c = cosine(rng), s = std::sqrt(1.0f - c * c);
    const Eigen::Vector3f n1(c, 0.0f, -s);
    const Eigen::AngleAxisf turn(angle(rng), Eigen::Vector3f::UnitX());
    const Eigen::Vector3f p(0.05f * k, 0.0f, 1.0f);
    cloud.add(p, n1);
    cloud.add(p + d, turn * n1 + Eigen::Vector3f(nudge(rng), 0.0f, 0.0f));
  }
  expect_kernel_equals_scalar_path(cloud, "turned");
}

TEST(PairBins, FeaturesNearBinEdgesMatchTheScalarPath) {
  /// Pairs built so that one feature lands within a hair of a bin edge of either histogram:
  /// closer than the polynomial's error for f1, within float rounding for f2 and f3.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit_interval(0.0, 1.0);
  const auto offset = [&](double smallest, double largest) {
    const double e = smallest * std::pow(largest / smallest, unit_interval(rng));
    return unit_interval(rng) < 0.5 ? -e : e;
  };
  const double pi = 3.14159265358979323846;
  Cloud cloud;
  const Eigen::Vector3d d(0.01, 0.0, 0.0);
  int k = 0;
  const auto add_pair = [&](const Eigen::Vector3d& n1, const Eigen::Vector3d& n2) {
    const Eigen::Vector3d p(0.05 * (k % 20), 0.05 * (k / 20), 1.0);
    ++k;
    cloud.add(p.cast<float>(), n1.cast<float>());
    cloud.add((p + d).cast<float>(), n2.cast<float>());
  };
  for (const int bins : {5, 11})
    for (int edge = 1; edge < bins; ++edge)
      for (int repeat = 0; repeat < 6; ++repeat) {
        /// f1 = θ: the target normal turned by θ from the source's within the plane ⟂ v.
        const Eigen::Vector3d n1 = Eigen::Vector3d(0.3, 0.0, -1.0).normalized();
        const Eigen::Vector3d v = d.cross(n1).normalized(), w = n1.cross(v);
        const double theta = -pi + 2.0 * pi * edge / bins + offset(1e-7, 3e-5);
        add_pair(n1, std::cos(theta) * n1 + std::sin(theta) * w);
        /// f2 = v·n2 at an edge of [−1, 1].
        const double c = -1.0 + 2.0 * edge / bins + offset(1e-9, 1e-6);
        add_pair(n1, c * v + std::sqrt(1.0 - c * c) * n1);
        /// f3 = the source's cosine with the line, the target normal perpendicular to it.
        const double a = -1.0 + 2.0 * edge / bins + offset(1e-9, 1e-6);
        add_pair(Eigen::Vector3d(a, 0.0, -std::sqrt(1.0 - a * a)), Eigen::Vector3d(0, 0.6, -0.8));
      }
  expect_kernel_equals_scalar_path(cloud, "edges");
}

}  // namespace
