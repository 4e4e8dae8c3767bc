#pragma once
/// Furniture and shape classes are built from closed parts (boxes, capped cylinders, any
/// primitive) placed in one model frame and merged into one coloured mesh. Every part is a
/// closed, outward-wound shell, so the union is watertight part by part: what a ray caster,
/// a rasterizer or a surface sampler needs, without a boolean union of the parts.

#include <Eigen/Geometry>

#include "render/mesh/triangle_mesh.hpp"

namespace kinsim::procedural {

class MeshAssembly {
 public:
  /// Axis-aligned box of edge lengths `size` centred at `centre`.
  void box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, const Rgb8& color);
  /// Box of edge lengths `size` whose centre and axes are `pose`'s.
  void box(const Eigen::Affine3d& pose, const Eigen::Vector3d& size, const Rgb8& color);
  /// Capped cylinder whose axis runs from `a` to `b`.
  void cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                const Rgb8& color);
  /// Any part, placed by `pose` (a rigid motion, or one with positive determinant so the
  /// winding stays outward).
  void add(const TriangleMesh& part, const Eigen::Affine3d& pose, const Rgb8& color);

  /// The merged mesh, with one colour per vertex.
  TriangleMesh take() { return std::move(mesh_); }

 private:
  TriangleMesh mesh_;
};

/// Rotation taking local +z to `axis` (any unit vector).
Eigen::Matrix3d rotation_from_z(const Eigen::Vector3d& axis);

/// Moves the mesh so that its bounding box is centred on the z axis and rests on z = 0: the
/// frame every generated model shares (standing on the floor at the origin).
void stand_on_origin(TriangleMesh& mesh);

}  // namespace kinsim::procedural
