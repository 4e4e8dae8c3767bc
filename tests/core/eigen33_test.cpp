/// The closed-form 3x3 solver against Eigen's iterative SelfAdjointEigenSolver.

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Eigenvalues>

#include "core/normals/eigen33.hpp"

namespace {

using kinsim::core::smallest_eigenpair;

/// Random covariance-like matrices: R·diag(λ)·Rᵀ with spread eigenvalues.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> random_symmetric(std::mt19937& rng, double flatness) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Matrix3d r =
      Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  const Eigen::Vector3d l(flatness * (1.1 + u(rng)), 0.5 + 0.4 * u(rng), 2.0 + u(rng));
  return (r * l.asDiagonal() * r.transpose()).cast<Scalar>();
}

template <typename Scalar>
void check(double flatness, double vector_tol, double value_tol, double residual_tol) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Matrix<Scalar, 3, 3> m = random_symmetric<Scalar>(rng, flatness);
    Scalar value;
    Eigen::Matrix<Scalar, 3, 1> vec;
    smallest_eigenpair(m, value, vec);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ref(m.template cast<double>());
    EXPECT_NEAR(double(value), ref.eigenvalues()(0), value_tol) << m;
    /// The residual, not the vector itself: with two close eigenvalues the eigenvector is
    /// ill-conditioned, but a good solver still returns an accurate eigenpair.
    const Eigen::Vector3d v = vec.template cast<double>();
    EXPECT_NEAR(v.norm(), 1.0, vector_tol);
    EXPECT_LT((m.template cast<double>() * v - double(value) * v).norm(), residual_tol) << m;
    /// Where the gap is wide, the vector itself is determined.
    if (ref.eigenvalues()(1) - ref.eigenvalues()(0) > 0.1) {
      EXPECT_NEAR(std::abs(v.dot(ref.eigenvectors().col(0))), 1.0, 100 * vector_tol) << m;
    }
  }
}

TEST(Eigen33, MatchesSelfAdjointEigenSolverInDouble) {
  check<double>(0.1, 1e-9, 1e-9, 1e-9);
}

/// In float the trigonometric cubic (PCL's own formula, kept for equality with PCL) leaves
/// eigenvalue and residual errors up to ~1e-4 of |A| where two eigenvalues are close; the
/// double path does not.
TEST(Eigen33, MatchesSelfAdjointEigenSolverInFloat) {
  check<float>(0.1, 1e-5, 3e-4, 5e-4);
}

TEST(Eigen33, NearPlanarNeighbourhoods) {
  /// λ0 ≈ 1e-6 of λ2: a plane with sub-millimetre noise at centimetre scale.
  check<double>(1e-6, 1e-9, 1e-9, 1e-9);
  check<float>(1e-4, 1e-5, 3e-4, 5e-4);
}

TEST(Eigen33, DiagonalAndScaledMatrices) {
  Eigen::Matrix3d m = Eigen::Vector3d(3e-8, 1e-8, 2e-8).asDiagonal();
  double value;
  Eigen::Vector3d vec;
  smallest_eigenpair(m, value, vec);
  EXPECT_NEAR(value, 1e-8, 1e-20);
  EXPECT_NEAR(std::abs(vec.y()), 1.0, 1e-12);
}

}  // namespace
