#include "recognition/segmentation/plane_prism.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>  // cross()

namespace kinsim::recognition {

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Andrew's monotone chain: the convex hull, counter-clockwise, without collinear corners.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return {};
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  if (h.size() < 3) return {};
  return h;
}

}  // namespace

PlanePrism::PlanePrism(const Eigen::Vector4f& plane, const std::vector<Eigen::Vector3f>& inliers,
                       double min_height, double max_height)
    : normal_(plane.head<3>().cast<double>().normalized()),
      offset_(double(plane[3]) / plane.head<3>().cast<double>().norm()),
      min_height_(min_height),
      max_height_(max_height) {
  // Any unit vector across the normal, then the third axis of a right-handed frame.
  const Eigen::Vector3d seed =
      std::abs(normal_.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u_ = normal_.cross(seed).normalized();
  v_ = normal_.cross(u_);
  std::vector<Eigen::Vector2d> feet;
  feet.reserve(inliers.size());
  for (const Eigen::Vector3f& p : inliers) feet.push_back(in_plane(p));
  hull_ = convex_hull(std::move(feet));
}

Eigen::Vector2d PlanePrism::in_plane(const Eigen::Vector3f& p) const {
  const Eigen::Vector3d q = p.cast<double>();
  return {u_.dot(q), v_.dot(q)};
}

bool PlanePrism::contains(const Eigen::Vector3f& p) const {
  if (hull_.empty()) return false;
  const double h = normal_.dot(p.cast<double>()) + offset_;
  if (!(h > min_height_ && h <= max_height_)) return false;
  const Eigen::Vector2d f = in_plane(p);
  for (std::size_t i = 0, j = hull_.size() - 1; i < hull_.size(); j = i++)
    if (cross(hull_[j], hull_[i], f) < 0) return false;
  return true;
}

}  // namespace kinsim::recognition
