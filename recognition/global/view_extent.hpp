#pragma once
/// The metric size of one object view, in a gravity-aligned frame known from the sensor's pose
/// (the floor is the world's z = 0 plane, z up). VFH is scale-invariant, but Caran's classes
/// differ in size: a chair's back ends below a bookshelf's top, a table's top is wider than a
/// chair's seat. These few figures, appended to the VFH row, let the SVM see it. Only spans
/// across the line of sight: the Kinect's depth noise (several cm at 3.5 m) lies along it, so a
/// span in depth would measure the noise. Robust quantiles instead of extremes, so a few flying
/// pixels do not set them.

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace kinsim::recognition {

inline constexpr std::size_t kViewExtentFigures = 3;

/// Figures in m: the top's height above the floor (the 98% height quantile), the visible
/// height span (98% minus 2% quantile) and the width: the span (2% to 98%) along the floor's
/// horizontal direction square to the line of sight to the points' centroid.
struct ViewExtent {
  float top = 0, height = 0, width = 0;
  std::array<float, kViewExtentFigures> figures() const { return {top, height, width}; }
};

/// `points` in the sensor's optical frame, `camera_in_world` the optical frame's pose in the
/// world. Non-finite points are skipped; throws std::invalid_argument when none is left.
ViewExtent view_extent(const std::vector<Eigen::Vector3f>& points,
                       const Eigen::Isometry3d& camera_in_world);

}  // namespace kinsim::recognition
