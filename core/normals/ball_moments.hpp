#pragma once
/// The sums a neighbourhood's covariance is built from, for every valid point within r of a
/// query point, gathered by scanning the query's ball footprint over the frame's coordinates
/// in SIMD lanes: the hot loop of the exact normals.

#include <cstddef>
#include <memory>

#include <Eigen/Core>

#include "core/cloud/organized_cloud.hpp"
#include "core/normals/ball_footprint.hpp"

namespace kinsim::core {

/// An organized cloud's coordinates as three arrays (structure of arrays), rows padded with
/// NaN to whole blocks of kLanes columns and aligned to them, so the scan reads each block with
/// one aligned load per coordinate.
class CoordinateGrid {
 public:
  static constexpr int kLanes = 16;
  explicit CoordinateGrid(const OrganizedCloud& cloud);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t stride() const { return stride_; }  ///< floats per padded row
  const float* x() const { return x_; }
  const float* y() const { return y_; }
  const float* z() const { return z_; }

 private:
  int width_, height_;
  std::size_t stride_;
  std::unique_ptr<float[]> storage_;
  const float *x_, *y_, *z_;
};

/// Neighbours p of a query q with float |p − q|² < r² (as PCL's kd-tree tests it): their
/// count and the sums of the centred coordinates d = p − q in PCL's accumulator order
/// (xx xy xz yy yz zz x y z).
///
/// Pixel column u always feeds SIMD lane u mod kLanes, each lane adds its neighbours in row
/// order, and the lanes are added in a fixed order at the end: the sums depend only on the
/// neighbour set, not on the footprint scanned, the queries scanned together, the thread, or
/// the SIMD width the CPU offers.
struct BallMoments {
  int count = 0;
  float sums[9] = {};
};

/// Moments of q's neighbourhood, scanning `rows` (a footprint of q's ball, or of any ball
/// that holds it).
BallMoments ball_moments(const CoordinateGrid& grid, const Eigen::Vector3f& q, float radius,
                         const BallRows& rows);

/// Moments of two queries in one scan of `rows`, which must hold both balls: the loads and the
/// loop are shared, and each result equals ball_moments of its query alone.
void ball_moments_pair(const CoordinateGrid& grid, const Eigen::Vector3f& q0,
                       const Eigen::Vector3f& q1, float radius, const BallRows& rows,
                       BallMoments& m0, BallMoments& m1);

}  // namespace kinsim::core
