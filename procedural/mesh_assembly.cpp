#include "procedural/mesh_assembly.hpp"

#include "render/mesh/primitives.hpp"

namespace kinsim::procedural {

Eigen::Matrix3d rotation_from_z(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized())
      .toRotationMatrix();
}

void MeshAssembly::add(const TriangleMesh& part, const Eigen::Affine3d& pose, const Rgb8& color) {
  const auto first = static_cast<std::uint32_t>(mesh_.vertices.size());
  const Eigen::Affine3f f = pose.cast<float>();
  for (const Eigen::Vector3f& v : part.vertices) {
    mesh_.vertices.push_back(f * v);
    mesh_.colors.push_back(color);
  }
  for (const auto& t : part.triangles)
    mesh_.triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
}

void MeshAssembly::box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
                       const Rgb8& color) {
  add(primitives::box(size), Eigen::Affine3d(Eigen::Translation3d(centre)), color);
}

void MeshAssembly::box(const Eigen::Affine3d& pose, const Eigen::Vector3d& size,
                       const Rgb8& color) {
  add(primitives::box(size), pose, color);
}

void MeshAssembly::cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                            const Rgb8& color) {
  const Eigen::Vector3d axis = b - a;
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.linear() = rotation_from_z(axis);
  pose.translation() = 0.5 * (a + b);
  add(primitives::cylinder(radius, axis.norm()), pose, color);
}

void stand_on_origin(TriangleMesh& mesh) {
  if (mesh.vertices.empty()) return;
  Eigen::Vector3f lo = mesh.vertices.front(), hi = lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3f shift(-0.5f * (lo.x() + hi.x()), -0.5f * (lo.y() + hi.y()), -lo.z());
  for (auto& v : mesh.vertices) v += shift;
}

}  // namespace kinsim::procedural
