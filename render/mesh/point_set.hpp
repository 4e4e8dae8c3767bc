#pragma once
/// An unorganized set of points with optional colours and normals (mesh conversion output).

#include <vector>

#include <Eigen/Core>

#include "render/mesh/triangle_mesh.hpp"

namespace kinsim {

struct PointSet {
  std::vector<Eigen::Vector3f> points;
  std::vector<Rgb8> colors;              ///< empty or one per point
  std::vector<Eigen::Vector3f> normals;  ///< empty or one per point
  std::size_t size() const { return points.size(); }
};

}  // namespace kinsim
