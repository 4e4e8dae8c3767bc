#pragma once
/// The core's view of an organized depth frame: a width x height grid of points in the
/// sensor's optical frame, NaN where the sensor returned nothing, plus the intrinsics that
/// bound where a metric neighbourhood can fall in the grid.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace kinsim::core {

struct Intrinsics {
  double fx = 580.0, fy = 580.0, cx = 319.5, cy = 239.5;
};

struct OrganizedCloud {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> points;  ///< row-major, NaN = invalid
  Intrinsics intrinsics;
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();  ///< sensor origin, cloud frame

  std::size_t size() const { return points.size(); }
  bool organized() const { return height > 1 && std::size_t(width) * height == points.size(); }
  bool valid(std::size_t i) const { return points[i].allFinite(); }
  /// Counts points with finite coordinates.
  std::size_t valid_count() const;
};

}  // namespace kinsim::core
