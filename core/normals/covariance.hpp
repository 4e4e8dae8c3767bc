#pragma once
/// Mean-free covariance of a neighbourhood, accumulated as PCL 1.13's
/// computeMeanAndCovarianceMatrix does (common/impl/centroid.hpp): one pass in float over the
/// points shifted by the first neighbour, sums divided by N (not N − 1). The shift keeps the
/// one-pass formula E[xxᵀ] − E[x]E[x]ᵀ precise for clouds far from the origin, and reproducing
/// its float rounding is what lets the exact normals agree with PCL to 1e-4.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace kinsim::core {

/// Covariance from the neighbourhood's sums in PCL's accumulator order (xx xy xz yy yz zz x y
/// z) over its n > 0 points, centred on any point: each sum divided by n, then the means'
/// products subtracted, as PCL does.
inline void covariance_from_sums(const float* sums, std::size_t n, Eigen::Matrix3f& covariance) {
  Eigen::Matrix<float, 1, 9, Eigen::RowMajor> accu =
      Eigen::Map<const Eigen::Matrix<float, 1, 9, Eigen::RowMajor>>(sums);
  accu /= static_cast<float>(n);
  covariance(0, 0) = accu[0] - accu[6] * accu[6];
  covariance(1, 0) = accu[1] - accu[6] * accu[7];
  covariance(2, 0) = accu[2] - accu[6] * accu[8];
  covariance(1, 1) = accu[3] - accu[7] * accu[7];
  covariance(2, 1) = accu[4] - accu[7] * accu[8];
  covariance(2, 2) = accu[5] - accu[8] * accu[8];
  covariance(0, 1) = covariance(1, 0);
  covariance(0, 2) = covariance(2, 0);
  covariance(1, 2) = covariance(2, 1);
}

/// Covariance of points[indices[0..n)]; all indexed points are finite. Returns false for n = 0.
inline bool neighbourhood_covariance(const std::vector<Eigen::Vector3f>& points, const int* indices,
                                     std::size_t n, Eigen::Matrix3f& covariance) {
  if (n == 0) return false;
  float accu[9] = {};
  const Eigen::Vector3f k = points[indices[0]];
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::Vector3f& p = points[indices[j]];
    const float x = p.x() - k.x(), y = p.y() - k.y(), z = p.z() - k.z();
    accu[0] += x * x;
    accu[1] += x * y;
    accu[2] += x * z;
    accu[3] += y * y;
    accu[4] += y * z;
    accu[5] += z * z;
    accu[6] += x;
    accu[7] += y;
    accu[8] += z;
  }
  covariance_from_sums(accu, n, covariance);
  return true;
}

}  // namespace kinsim::core
