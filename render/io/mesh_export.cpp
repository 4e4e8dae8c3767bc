#include "render/io/mesh_export.hpp"

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "common/atomic_file.hpp"

namespace kinsim {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "binary_little_endian PLY is written straight from host memory");

TriangleMesh merged_mesh(const Model& model) {
  TriangleMesh out;
  const auto transforms = model.part_transforms(0.0);
  for (std::size_t p = 0; p < model.parts.size(); ++p) {
    const TriangleMesh& m = model.parts[p].mesh;
    const Eigen::Affine3f to_model = transforms[p].cast<float>();  // root included
    const auto first = static_cast<std::uint32_t>(out.vertices.size());
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      out.vertices.push_back(to_model * m.vertices[i]);
      out.colors.push_back(m.colors.size() == m.vertices.size() ? m.colors[i] : m.base_color);
    }
    for (const auto& t : m.triangles)
      out.triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
  }
  return out;
}

std::string model_obj_text(const Model& model) {
  const TriangleMesh m = merged_mesh(model);
  std::string text = "# " + model.source + "\n# metres, z up; vertex colours as v x y z r g b\n";
  char line[160];
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const auto& v = m.vertices[i];
    const auto& c = m.colors[i];
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g %.6g %.6g %.6g\n", v.x(), v.y(), v.z(),
                  c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
    text += line;
  }
  for (const auto& t : m.triangles) {
    std::snprintf(line, sizeof line, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
    text += line;
  }
  return text;
}

std::string model_ply_bytes(const Model& model) {
  const TriangleMesh m = merged_mesh(model);
  std::string bytes = "ply\nformat binary_little_endian 1.0\ncomment " + model.source +
                      "\nelement vertex " + std::to_string(m.vertices.size()) +
                      "\nproperty float x\nproperty float y\nproperty float z\n"
                      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                      "element face " +
                      std::to_string(m.triangles.size()) +
                      "\nproperty list uchar uint vertex_indices\nend_header\n";
  std::size_t at = bytes.size();
  bytes.resize(at + m.vertices.size() * 15 + m.triangles.size() * 13);
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    std::memcpy(&bytes[at], m.vertices[i].data(), 12);
    std::memcpy(&bytes[at + 12], m.colors[i].data(), 3);
    at += 15;
  }
  for (const auto& t : m.triangles) {
    bytes[at] = 3;
    std::memcpy(&bytes[at + 1], t.data(), 12);
    at += 13;
  }
  return bytes;
}

void write_model_file(const std::filesystem::path& file, const Model& model) {
  const std::string ext = file.extension().string();
  std::string bytes;
  if (ext == ".glb")
    bytes = model_gltf_bytes(model, true);
  else if (ext == ".gltf")
    bytes = model_gltf_bytes(model, false);
  else if (ext == ".obj")
    bytes = model_obj_text(model);
  else if (ext == ".ply")
    bytes = model_ply_bytes(model);
  else
    throw std::runtime_error(file.string() + ": unknown mesh format '" + ext +
                             "' (expected .glb, .gltf, .obj or .ply)");
  write_file_atomic(file, bytes);
}

}  // namespace kinsim
