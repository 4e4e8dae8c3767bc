/// The fast normals' batch solver against Eigen's iterative SelfAdjointEigenSolver in double,
/// on random covariance-like matrices and on the window covariances of a real frame.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "core/io/pcd_cloud.hpp"
#include "core/normals/smallest_eigenpairs.hpp"

namespace {

using namespace kinsim::core;

/// Matrices as six arrays, solved in one batch.
struct Batch {
  std::vector<double> xx, xy, xz, yy, yz, zz;
  std::vector<float> nx, ny, nz, curvature;

  void add(const Eigen::Matrix3d& m) {
    xx.push_back(m(0, 0)), xy.push_back(m(0, 1)), xz.push_back(m(0, 2));
    yy.push_back(m(1, 1)), yz.push_back(m(1, 2)), zz.push_back(m(2, 2));
  }
  Eigen::Matrix3d matrix(std::size_t i) const {
    Eigen::Matrix3d m;
    m << xx[i], xy[i], xz[i], xy[i], yy[i], yz[i], xz[i], yz[i], zz[i];
    return m;
  }
  void solve() {
    for (auto* v : {&nx, &ny, &nz, &curvature}) v->assign(xx.size(), 0.0f);
    smallest_eigenpairs({xx.data(), xy.data(), xz.data(), yy.data(), yz.data(), zz.data()},
                        xx.size(), {nx.data(), ny.data(), nz.data(), curvature.data()});
  }
};

/// R·diag(λ)·Rᵀ with λ0 = flatness·λ1, seen from a point `offset` away from the origin the
/// covariance does not depend on; scaled to `size` (metres² of a window at 1 m: ~1e-5).
Eigen::Matrix3d random_covariance(std::mt19937& rng, double flatness, double size) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Matrix3d r =
      Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  const double l2 = 1.0, l1 = 0.5 + 0.45 * u(rng);
  const Eigen::Vector3d l(flatness * l1 * (1.1 + u(rng)), l1, l2);
  return size * (r * l.asDiagonal() * r.transpose());
}

/// Angle (rad) between the batch's vector and the double reference's smallest eigenvector,
/// and the curvature error, for matrix i.
std::pair<double, double> errors(const Batch& b, std::size_t i) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ref(b.matrix(i));
  const Eigen::Vector3d v(b.nx[i], b.ny[i], b.nz[i]);
  const double angle =
      std::acos(std::min(1.0, std::abs(v.normalized().dot(ref.eigenvectors().col(0)))));
  const double curvature = ref.eigenvalues()(0) / ref.eigenvalues().sum();
  return {angle, std::abs(b.curvature[i] - curvature)};
}

TEST(SmallestEigenpairs, MatchesDoubleSolverOnRandomCovariances) {
  std::mt19937 rng(11);
  Batch b;
  /// Near-planar to rounded neighbourhoods, at millimetre to metre scales.
  for (const double flatness : {1e-8, 1e-4, 1e-2, 0.3})
    for (const double size : {1e-8, 1e-5, 1.0})
      for (int k = 0; k < 500; ++k) b.add(random_covariance(rng, flatness, size));
  b.solve();
  for (std::size_t i = 0; i < b.xx.size(); ++i) {
    const auto [angle, curvature] = errors(b, i);
    /// float output rounding (6e-8) dominates; the double solve itself is far more precise.
    EXPECT_LT(angle, 1e-6) << b.matrix(i);
    EXPECT_LT(curvature, 1e-7) << b.matrix(i);
    EXPECT_NEAR(Eigen::Vector3d(b.nx[i], b.ny[i], b.nz[i]).norm(), 1.0, 1e-6);
  }
}

TEST(SmallestEigenpairs, MatchesDoubleSolverOnRealWindowCovariances) {
  /// Every 10x10 window's covariance of a real stereo frame (about 1 m away, so mean-free
  /// coordinates in double): the fast normals' actual inputs.
  const OrganizedCloud cloud = to_organized_cloud(
      read_pcd(std::string(KINSIM_TEST_DATA_DIR) + "/table_scene_mug_stereo_textured.pcd"));
  Batch b;
  for (int v = 0; v + 10 <= cloud.height; v += 7)
    for (int u = 0; u + 10 <= cloud.width; u += 7) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
      int n = 0;
      for (int y = v; y < v + 10; ++y)
        for (int x = u; x < u + 10; ++x) {
          const Eigen::Vector3f& p = cloud.points[std::size_t(y) * cloud.width + x];
          if (!p.allFinite()) continue;
          sum += p.cast<double>(), ++n;
        }
      if (n < 3) continue;
      const Eigen::Vector3d mean = sum / n;
      for (int y = v; y < v + 10; ++y)
        for (int x = u; x < u + 10; ++x) {
          const Eigen::Vector3f& p = cloud.points[std::size_t(y) * cloud.width + x];
          if (p.allFinite())
            outer += (p.cast<double>() - mean) * (p.cast<double>() - mean).transpose();
        }
      b.add(outer / n);
    }
  ASSERT_GT(b.xx.size(), 3000u);
  b.solve();
  std::vector<double> angles;
  for (std::size_t i = 0; i < b.xx.size(); ++i) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ref(b.matrix(i));
    const Eigen::Vector3d l = ref.eigenvalues();
    const auto [angle, curvature] = errors(b, i);
    EXPECT_LT(curvature, 1e-6) << b.matrix(i);
    /// The eigenvector's own condition: a perturbation ε·|A| turns it by about ε·|A| / gap.
    if (l(1) - l(0) > 1e-6 * l(2)) {
      EXPECT_LT(angle, 1e-4) << b.matrix(i);
    }
    angles.push_back(angle);
  }
  std::sort(angles.begin(), angles.end());
  EXPECT_LT(angles[angles.size() * 999 / 1000], 1e-6);
}

TEST(SmallestEigenpairs, ZeroAndIsotropicMatricesHaveNoNormal) {
  Batch b;
  b.add(Eigen::Matrix3d::Zero());
  b.add(2.5 * Eigen::Matrix3d::Identity());
  b.solve();
  EXPECT_TRUE(std::isnan(b.nx[0]));
  EXPECT_EQ(b.curvature[0], 0.0f);
  EXPECT_TRUE(std::isnan(b.nx[1]));
  EXPECT_NEAR(b.curvature[1], 1.0 / 3.0, 1e-7);
}

TEST(SmallestEigenpairs, SameBitsWhereverAMatrixSitsInTheBatch) {
  /// Batches of 1 to 40 run the scalar remainder, the vector body or both: a matrix's result
  /// must not depend on which, nor on its neighbours.
  std::mt19937 rng(3);
  Batch all;
  for (int k = 0; k < 40; ++k) all.add(random_covariance(rng, 1e-3, 1e-5));
  all.solve();
  for (std::size_t offset : {0u, 1u, 5u, 13u}) {
    for (std::size_t count = 1; offset + count <= 40; count += 3) {
      Batch part;
      for (std::size_t i = offset; i < offset + count; ++i) part.add(all.matrix(i));
      part.solve();
      for (std::size_t i = 0; i < count; ++i) {
        EXPECT_EQ(0, std::memcmp(&part.nx[i], &all.nx[offset + i], 4));
        EXPECT_EQ(0, std::memcmp(&part.ny[i], &all.ny[offset + i], 4));
        EXPECT_EQ(0, std::memcmp(&part.nz[i], &all.nz[offset + i], 4));
        EXPECT_EQ(0, std::memcmp(&part.curvature[i], &all.curvature[offset + i], 4));
      }
    }
  }
}

}  // namespace
