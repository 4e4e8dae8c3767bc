#pragma once
/// The sums a neighbourhood's covariance is built from, for every valid point within r of a
/// query point, gathered by scanning the query's ball footprint over the frame's coordinates
/// in SIMD lanes: the hot loop of the exact normals.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/cloud/organized_cloud.hpp"
#include "core/normals/ball_footprint.hpp"

namespace kinsim::core {

/// An organized cloud's coordinates as three arrays (structure of arrays), each row padded to
/// a multiple of kLanes with NaN so a lane-wide load that starts inside a row never reads a
/// point of the next row.
struct CoordinateGrid {
  static constexpr int kLanes = 16;
  int width = 0, height = 0;
  std::size_t stride = 0;  ///< floats per padded row
  std::vector<float> x, y, z;

  explicit CoordinateGrid(const OrganizedCloud& cloud);
};

/// Neighbours p of a query q with float |p − q|² < r² (as PCL's kd-tree tests it): their
/// count and the sums of the centred coordinates d = p − q in PCL's accumulator order
/// (xx xy xz yy yz zz x y z). Lane partial sums are added in a fixed order, so the result does
/// not depend on the thread or the SIMD width the CPU offers.
struct BallMoments {
  int count = 0;
  float sums[9] = {};
};

/// Moments of q's neighbourhood; `spans` (from BallFootprint::rows) start at row0.
BallMoments ball_moments(const CoordinateGrid& grid, const Eigen::Vector3f& q, float radius,
                         int row0, const std::vector<RowSpan>& spans);

}  // namespace kinsim::core
