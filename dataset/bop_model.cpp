#include "dataset/bop_model.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>

#include <Eigen/Geometry>

namespace kinsim::bop {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "binary_little_endian PLY is written straight from host memory");

namespace {

constexpr float kMillimetres = 1000.0f;

Rgb8 vertex_color(const TriangleMesh& mesh, std::size_t i) {
  if (mesh.texture && mesh.uvs.size() == mesh.vertices.size())
    return mesh.texture->sample_bilinear(mesh.uvs[i].x(), mesh.uvs[i].y());
  if (mesh.colors.size() == mesh.vertices.size()) return mesh.colors[i];
  return mesh.base_color;
}

/// Sums each triangle's area-weighted normal into its vertices, then normalizes.
std::vector<Eigen::Vector3f> vertex_normals(const BopModel& m) {
  std::vector<Eigen::Vector3f> n(m.vertices.size(), Eigen::Vector3f::Zero());
  for (const auto& t : m.triangles) {
    const Eigen::Vector3f face =
        (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    for (std::uint32_t v : t) n[v] += face;
  }
  for (Eigen::Vector3f& v : n) {
    const float length = v.norm();
    v = length > 0 ? Eigen::Vector3f(v / length) : Eigen::Vector3f::Zero();
  }
  return n;
}

template <typename T>
void append(std::string& bytes, const T& value) {
  const std::size_t at = bytes.size();
  bytes.resize(at + sizeof(T));
  std::memcpy(&bytes[at], &value, sizeof(T));
}

}  // namespace

BopModel bop_model(const WorldObject& object) {
  BopModel out;
  const std::vector<Eigen::Affine3d> placed = object.part_transforms(0.0);
  const Eigen::Isometry3d object_from_world = object.pose_at(0.0).inverse();
  for (std::size_t p = 0; p < placed.size(); ++p) {
    const TriangleMesh& mesh = object.model->parts[p].mesh;
    const Eigen::Affine3f to_model = (object_from_world * placed[p]).cast<float>();
    const auto first = static_cast<std::uint32_t>(out.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      out.vertices.push_back(kMillimetres * (to_model * mesh.vertices[i]));
      out.colors.push_back(vertex_color(mesh, i));
    }
    for (const auto& t : mesh.triangles)
      out.triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
  }
  out.normals = vertex_normals(out);
  return out;
}

std::string model_ply_bytes(const BopModel& m, const std::string& comment) {
  std::string bytes = "ply\nformat binary_little_endian 1.0\ncomment " + comment +
                      "\nelement vertex " + std::to_string(m.vertices.size()) +
                      "\nproperty float x\nproperty float y\nproperty float z\n"
                      "property float nx\nproperty float ny\nproperty float nz\n"
                      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                      "element face " +
                      std::to_string(m.triangles.size()) +
                      "\nproperty list uchar int vertex_indices\nend_header\n";
  bytes.reserve(bytes.size() + m.vertices.size() * 27 + m.triangles.size() * 13);
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) append(bytes, m.vertices[i][k]);
    for (int k = 0; k < 3; ++k) append(bytes, m.normals[i][k]);
    for (std::uint8_t c : m.colors[i]) append(bytes, c);
  }
  for (const auto& t : m.triangles) {
    append(bytes, std::uint8_t{3});
    for (std::uint32_t v : t) append(bytes, static_cast<std::int32_t>(v));
  }
  return bytes;
}

nlohmann::json model_info(const BopModel& m) {
  Eigen::AlignedBox3f box;
  for (const Eigen::Vector3f& v : m.vertices) box.extend(v);
  if (box.isEmpty()) box.extend(Eigen::Vector3f::Zero());
  const Eigen::Vector3f size = box.sizes();
  return {{"diameter", vertex_diameter(m.vertices)},
          {"min_x", box.min().x()},
          {"min_y", box.min().y()},
          {"min_z", box.min().z()},
          {"size_x", size.x()},
          {"size_y", size.y()},
          {"size_z", size.z()}};
}

double vertex_diameter(const std::vector<Eigen::Vector3f>& vertices) {
  // Two vertices i, j are at most r_i + r_j apart, r the distance to the bounds' centre: with
  // the vertices sorted by r, decreasing, a pair that cannot beat the best so far ends the scan.
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3f& v : vertices) box.extend(v.cast<double>());
  if (vertices.size() < 2) return 0.0;
  std::vector<Eigen::Vector3d> p(vertices.size());
  std::vector<double> r(vertices.size());
  std::vector<std::size_t> order(vertices.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    p[i] = vertices[i].cast<double>();
    r[i] = (p[i] - box.center()).norm();
  }
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return r[a] != r[b] ? r[a] > r[b] : a < b; });
  double best = 0.0;
  for (std::size_t a = 1; a < order.size(); ++a) {
    const std::size_t i = order[a];
    if (r[i] + r[order[0]] <= best) break;
    for (std::size_t b = 0; b < a; ++b) {
      const std::size_t j = order[b];
      if (r[i] + r[j] <= best) break;
      best = std::max(best, (p[i] - p[j]).norm());
    }
  }
  return best;
}

}  // namespace kinsim::bop
