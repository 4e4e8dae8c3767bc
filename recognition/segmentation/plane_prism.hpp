#pragma once
/// The prism over a plane's inliers: the space above their convex hull, up to a height. What
/// stands on a table lies in it; walls behind the table and the floor below it do not.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace kinsim::recognition {

class PlanePrism {
 public:
  /// `plane` is (n, d) with n a unit normal pointing to the side kept; `inliers` are points on
  /// the plane (at least 3 not on one line for a non-empty hull).
  PlanePrism(const Eigen::Vector4f& plane, const std::vector<Eigen::Vector3f>& inliers,
             double min_height, double max_height);

  /// True when p is min_height < n.p + d <= max_height above the plane and its foot lies inside
  /// the hull (or on its border).
  bool contains(const Eigen::Vector3f& p) const;
  /// The hull's corners, counter-clockwise in the plane's (u, v) coordinates.
  const std::vector<Eigen::Vector2d>& hull() const { return hull_; }

 private:
  Eigen::Vector2d in_plane(const Eigen::Vector3f& p) const;

  Eigen::Vector3d normal_, u_, v_;
  double offset_ = 0;
  double min_height_ = 0, max_height_ = 0;
  std::vector<Eigen::Vector2d> hull_;
};

}  // namespace kinsim::recognition
