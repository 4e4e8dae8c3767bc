#pragma once
/// Smallest eigenpair of a symmetric 3x3 matrix in closed form, written step for step as PCL
/// 1.13's pcl::eigen33 (common/impl/eigen.hpp) so the exact normals reproduce PCL's rounding:
/// scale by the largest coefficient, solve the characteristic cubic with the trigonometric
/// formula, then take the longest cross product of two rows of A − λ0·I as the eigenvector.
/// The fast method solves the same closed form in a vectorized batch (smallest_eigenpairs.hpp).

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace kinsim::core {

/// Roots of x² − b·x + c (with a zero root in roots(0)), as PCL's computeRoots2.
template <typename Scalar, typename Roots>
inline void quadratic_roots(const Scalar& b, const Scalar& c, Roots& roots) {
  roots(0) = Scalar(0);
  /// The 4.0 literal is a double in PCL too: the discriminant is formed in double, then rounded.
  Scalar d = Scalar(b * b - 4.0 * c);
  if (d < 0.0) d = 0.0;
  const Scalar sd = std::sqrt(d);
  roots(2) = 0.5f * (b + sd);
  roots(1) = 0.5f * (b - sd);
}

/// Eigenvalues of a symmetric matrix in increasing order (PCL's computeRoots).
template <typename Matrix, typename Roots>
inline void symmetric_roots(const Matrix& m, Roots& roots) {
  using Scalar = typename Matrix::Scalar;
  const Scalar c0 = m(0, 0) * m(1, 1) * m(2, 2) + Scalar(2) * m(0, 1) * m(0, 2) * m(1, 2) -
                    m(0, 0) * m(1, 2) * m(1, 2) - m(1, 1) * m(0, 2) * m(0, 2) -
                    m(2, 2) * m(0, 1) * m(0, 1);
  const Scalar c1 = m(0, 0) * m(1, 1) - m(0, 1) * m(0, 1) + m(0, 0) * m(2, 2) - m(0, 2) * m(0, 2) +
                    m(1, 1) * m(2, 2) - m(1, 2) * m(1, 2);
  const Scalar c2 = m(0, 0) + m(1, 1) + m(2, 2);

  if (std::abs(c0) < Eigen::NumTraits<Scalar>::epsilon()) {
    quadratic_roots(c2, c1, roots);  /// one root is 0
    return;
  }
  const Scalar s_inv3 = Scalar(1.0 / 3.0);
  const Scalar s_sqrt3 = std::sqrt(Scalar(3.0));
  const Scalar c2_over_3 = c2 * s_inv3;
  Scalar a_over_3 = (c1 - c2 * c2_over_3) * s_inv3;
  if (a_over_3 > Scalar(0)) a_over_3 = Scalar(0);
  const Scalar half_b = Scalar(0.5) * (c0 + c2_over_3 * (Scalar(2) * c2_over_3 * c2_over_3 - c1));
  Scalar q = half_b * half_b + a_over_3 * a_over_3 * a_over_3;
  if (q > Scalar(0)) q = Scalar(0);

  const Scalar rho = std::sqrt(-a_over_3);
  const Scalar theta = std::atan2(std::sqrt(-q), half_b) * s_inv3;
  const Scalar cos_theta = std::cos(theta);
  const Scalar sin_theta = std::sin(theta);
  roots(0) = c2_over_3 + Scalar(2) * rho * cos_theta;
  roots(1) = c2_over_3 - rho * (cos_theta + s_sqrt3 * sin_theta);
  roots(2) = c2_over_3 - rho * (cos_theta - s_sqrt3 * sin_theta);

  if (roots(0) >= roots(1)) std::swap(roots(0), roots(1));
  if (roots(1) >= roots(2)) {
    std::swap(roots(1), roots(2));
    if (roots(0) >= roots(1)) std::swap(roots(0), roots(1));
  }
  /// A covariance matrix is positive semi-definite: a non-positive root is rounding, and PCL
  /// then falls back to the quadratic with a zero root.
  if (roots(0) <= 0) quadratic_roots(c2, c1, roots);
}

/// Smallest eigenvalue and its unit eigenvector (sign arbitrary) of symmetric `mat`.
template <typename Scalar>
inline void smallest_eigenpair(const Eigen::Matrix<Scalar, 3, 3>& mat, Scalar& eigenvalue,
                               Eigen::Matrix<Scalar, 3, 1>& eigenvector) {
  using Matrix = Eigen::Matrix<Scalar, 3, 3>;
  using Vector = Eigen::Matrix<Scalar, 3, 1>;
  Scalar scale = mat.cwiseAbs().maxCoeff();
  if (scale <= std::numeric_limits<Scalar>::min()) scale = Scalar(1.0);
  Matrix scaled = mat / scale;

  Vector roots;
  symmetric_roots(scaled, roots);
  eigenvalue = roots(0) * scale;

  scaled.diagonal().array() -= roots(0);
  Matrix cross;
  cross << scaled.row(0).cross(scaled.row(1)), scaled.row(0).cross(scaled.row(2)),
      scaled.row(1).cross(scaled.row(2));
  const auto len = cross.rowwise().norm();
  typename Matrix::Index index;
  const Scalar length = len.maxCoeff(&index);
  eigenvector = cross.row(index) / length;
}

}  // namespace kinsim::core
