#include "harness/experiments/shapes/shape_truth.hpp"

#include <algorithm>
#include <cmath>

namespace kinsim::harness {

namespace {

using procedural::ShapeClass;
constexpr double kPlate = 0.01;  ///< m, the plates' thickness (shape_classes.cpp)
constexpr double kInner = 0.7, kOuter = 1.3;

int index_of(ShapeClass c) {
  return static_cast<int>(c);
}

/// Distance from p to the ray from `origin` along the unit `dir` (to the origin behind it).
double ray_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& origin,
                    const Eigen::Vector3d& dir) {
  const double t = std::max(0.0, (p - origin).dot(dir));
  return (p - origin - t * dir).norm();
}

/// Class of a point near creases: `vertex` (or infinity when none) and `edge` distances.
int crease_class(double vertex, double edge, double r) {
  if (vertex < kInner * r) return index_of(ShapeClass::kCorner);
  if (vertex < kOuter * r) return -1;
  if (edge < kInner * r) return index_of(ShapeClass::kEdge);
  if (edge < kOuter * r) return -1;
  return index_of(ShapeClass::kPlane);
}

int point_class(ShapeClass shape, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                const Eigen::AlignedBox3d& b, double r) {
  const double inf = std::numeric_limits<double>::infinity();
  // The floor is a second surface of every neighbourhood that reaches it (the corner's floor
  // plate is its own face and stays scored).
  if (shape != ShapeClass::kCorner && p.z() - b.min().z() < kOuter * r) return -1;
  switch (shape) {
    case ShapeClass::kSphere:
    case ShapeClass::kTorus:
      return index_of(shape);
    case ShapeClass::kPlane:
      return std::abs(n.x()) > 0.9 ? index_of(ShapeClass::kPlane) : -1;
    case ShapeClass::kEdge: {
      // Both large faces face +x at 45 degrees; the edge is the vertical line at the front.
      if (std::abs(n.z()) > 0.5 || n.x() < 0.5) return -1;
      const double edge = std::hypot(p.x() - b.max().x(), p.y());
      return crease_class(inf, edge, r);
    }
    case ShapeClass::kCorner: {
      // The inner faces: floor plate (+z), back plate (+x), side plate (+y).
      if (n.maxCoeff() < 0.9) return -1;
      const Eigen::Vector3d v = b.min() + Eigen::Vector3d::Constant(kPlate);
      const double edge = std::min({ray_distance(p, v, Eigen::Vector3d::UnitX()),
                                    ray_distance(p, v, Eigen::Vector3d::UnitY()),
                                    ray_distance(p, v, Eigen::Vector3d::UnitZ())});
      return crease_class((p - v).norm(), edge, r);
    }
    case ShapeClass::kCylinder: {
      const double top = b.max().z(), radius = 0.5 * (b.max().x() - b.min().x());
      if (n.z() > 0.9) {
        const double rim = radius - std::hypot(p.x(), p.y());
        return rim > kOuter * r ? index_of(ShapeClass::kPlane) : -1;
      }
      if (std::abs(n.z()) > 0.1) return -1;
      return top - p.z() > kOuter * r ? index_of(ShapeClass::kCylinder) : -1;
    }
    case ShapeClass::kCone:
      if (n.z() < -0.5) return -1;  // the base, seen from below only
      return p.z() - b.min().z() > kOuter * r ? index_of(ShapeClass::kCone) : -1;
  }
  return -1;
}

}  // namespace

const std::vector<std::string>& shape_class_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (int c = 0; c <= index_of(ShapeClass::kTorus); ++c)
      out.push_back(procedural::shape_class_name(static_cast<ShapeClass>(c)));
    return out;
  }();
  return names;
}

std::vector<int> shape_truth(const Frame& clean, ShapeClass shape,
                             const Eigen::AlignedBox3d& bounds, float radius,
                             std::uint16_t object_label) {
  std::vector<int> truth(clean.size(), -1);
  const Eigen::Isometry3d& pose = clean.world_from_camera;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    if (clean.instance_id[i] != object_label) continue;
    if (!clean.points[i].allFinite() || !clean.normals[i].allFinite()) continue;
    const Eigen::Vector3d p = pose * clean.points[i].cast<double>();
    const Eigen::Vector3d n = pose.linear() * clean.normals[i].cast<double>();
    truth[i] = point_class(shape, p, n, bounds, double(radius));
  }
  return truth;
}

}  // namespace kinsim::harness
