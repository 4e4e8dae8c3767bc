#include "render/mesh/surface_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinsim {
namespace {

constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ull;

/// splitmix64's output function.
std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Counter-based splitmix64: draw `stream` of sample `index` depends only on (seed, index,
/// stream), so results do not hinge on the standard library or on evaluation order.
double uniform01(std::uint64_t seed, std::uint64_t index, std::uint64_t stream) {
  const std::uint64_t counter = index * 3 + stream + 1;
  const std::uint64_t bits = mix64(mix64(seed) + kGolden * counter);
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

bool valid(const TriangleMesh& m, const std::array<std::uint32_t, 3>& t) {
  const std::size_t n = m.vertices.size();
  return t[0] < n && t[1] < n && t[2] < n;
}

/// Normals map with the inverse transpose, which keeps them outward even under mirroring.
Eigen::Matrix3d normal_matrix(const Eigen::Affine3d& t) {
  return t.linear().inverse().transpose();
}

Eigen::Vector3f nan_vector() {
  return Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
}

Rgb8 vertex_color(const TriangleMesh& m, std::size_t v) {
  if (m.texture && m.uvs.size() == m.vertices.size()) {
    return m.texture->sample_bilinear(m.uvs[v].x(), m.uvs[v].y());
  }
  if (m.colors.size() == m.vertices.size()) return m.colors[v];
  return m.base_color;
}

void append_vertices(const TriangleMesh& mesh, const Eigen::Affine3d& t, PointSet& out) {
  // Area-weighted normals: the unnormalized cross product is twice the triangle area.
  std::vector<Eigen::Vector3d> sum(mesh.vertices.size(), Eigen::Vector3d::Zero());
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& tri : mesh.triangles) {
    if (!valid(mesh, tri)) continue;
    const Eigen::Vector3d a = mesh.vertices[tri[0]].cast<double>();
    const Eigen::Vector3d n =
        (mesh.vertices[tri[1]].cast<double>() - a).cross(mesh.vertices[tri[2]].cast<double>() - a);
    for (std::uint32_t v : tri) {
      sum[v] += n;
      used[v] = true;
    }
  }
  const Eigen::Matrix3d nm = normal_matrix(t);
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!used[v]) continue;  // not on the surface
    out.points.push_back((t * mesh.vertices[v].cast<double>()).cast<float>());
    out.colors.push_back(vertex_color(mesh, v));
    const Eigen::Vector3d n = nm * sum[v];
    out.normals.push_back(n.norm() > 0.0 ? n.normalized().cast<float>() : nan_vector());
  }
}

/// A triangle of some part in the model frame.
struct PlacedTriangle {
  const TriangleMesh* mesh;
  std::uint32_t index;
  Eigen::Vector3d a, b, c;
  bool mirrored;  ///< the transform flips winding, so the cross product points inward
};

std::vector<PlacedTriangle> placed_triangles(const Model& model) {
  const std::vector<Eigen::Affine3d> transforms = model.part_transforms(0.0);
  std::vector<PlacedTriangle> out;
  for (std::size_t p = 0; p < model.parts.size(); ++p) {
    const TriangleMesh& mesh = model.parts[p].mesh;
    const Eigen::Affine3d& t = transforms[p];
    const bool mirrored = t.linear().determinant() < 0.0;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const auto& tri = mesh.triangles[i];
      if (!valid(mesh, tri)) continue;
      out.push_back({&mesh, static_cast<std::uint32_t>(i), t * mesh.vertices[tri[0]].cast<double>(),
                     t * mesh.vertices[tri[1]].cast<double>(),
                     t * mesh.vertices[tri[2]].cast<double>(), mirrored});
    }
  }
  return out;
}

}  // namespace

PointSet model_vertices(const Model& model) {
  PointSet out;
  const std::vector<Eigen::Affine3d> transforms = model.part_transforms(0.0);
  for (std::size_t p = 0; p < model.parts.size(); ++p) {
    append_vertices(model.parts[p].mesh, transforms[p], out);
  }
  return out;
}

PointSet sample_surface(const Model& model, std::size_t count, std::uint64_t seed) {
  PointSet out;
  const std::vector<PlacedTriangle> tris = placed_triangles(model);
  std::vector<double> cdf(tris.size());
  double total = 0.0;
  std::size_t last_positive = 0;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const double area = 0.5 * (tris[i].b - tris[i].a).cross(tris[i].c - tris[i].a).norm();
    if (std::isfinite(area) && area > 0.0) {
      total += area;
      last_positive = i;
    }
    cdf[i] = total;
  }
  if (count == 0 || !(total > 0.0)) return out;
  out.points.reserve(count);
  out.colors.reserve(count);
  out.normals.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double pick = uniform01(seed, k, 0) * total;
    std::size_t i =
        static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), pick) - cdf.begin());
    i = std::min(i, last_positive);
    // Folding the unit square onto the triangle keeps the density uniform.
    double b1 = uniform01(seed, k, 1);
    double b2 = uniform01(seed, k, 2);
    if (b1 + b2 > 1.0) {
      b1 = 1.0 - b1;
      b2 = 1.0 - b2;
    }
    const PlacedTriangle& t = tris[i];
    const Eigen::Vector3d p = (1.0 - b1 - b2) * t.a + b1 * t.b + b2 * t.c;
    Eigen::Vector3d n = (t.b - t.a).cross(t.c - t.a).normalized();
    if (t.mirrored) n = -n;
    out.points.push_back(p.cast<float>());
    out.normals.push_back(n.cast<float>());
    out.colors.push_back(t.mesh->color_at(t.index, static_cast<float>(b1), static_cast<float>(b2)));
  }
  return out;
}

}  // namespace kinsim
