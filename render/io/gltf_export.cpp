/// glTF 2.0 documents through tinygltf's writer (the same library the importer reads with).

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <tiny_gltf.h>

#include "render/io/mesh_export.hpp"

namespace kinsim {

namespace {

/// sRGB-encoded byte to glTF's linear colour: the inverse of what the importer applies.
float srgb_byte_to_linear(std::uint8_t v) {
  const double c = v / 255.0;
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

/// Appends `bytes` to the buffer at a 4-byte boundary and adds a view of them.
int add_view(tinygltf::Model& doc, const void* bytes, std::size_t size, int target) {
  auto& data = doc.buffers[0].data;
  data.resize((data.size() + 3) & ~std::size_t{3});
  const std::size_t offset = data.size();
  data.resize(offset + size);
  std::memcpy(data.data() + offset, bytes, size);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = size;
  view.target = target;
  doc.bufferViews.push_back(view);
  return static_cast<int>(doc.bufferViews.size() - 1);
}

int add_accessor(tinygltf::Model& doc, int view, int component, int type, std::size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = component;
  a.type = type;
  a.count = count;
  doc.accessors.push_back(a);
  return static_cast<int>(doc.accessors.size() - 1);
}

}  // namespace

std::string model_gltf_bytes(const Model& model, bool binary) {
  const TriangleMesh m = merged_mesh(model);
  if (m.triangles.empty()) throw std::runtime_error(model.source + ": nothing to export");
  tinygltf::Model doc;
  doc.asset.version = "2.0";
  doc.asset.generator = "kinsim";
  doc.buffers.emplace_back();

  // glTF is y up: (x, y, z) with z up is (x, z, -y) with y up.
  std::vector<float> positions, colors;
  std::vector<double> lo(3, 1e300), hi(3, -1e300);
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3f& v = m.vertices[i];
    const float p[3] = {v.x(), v.z(), -v.y()};
    for (int k = 0; k < 3; ++k) {
      positions.push_back(p[k]);
      lo[k] = std::min(lo[k], double(p[k]));
      hi[k] = std::max(hi[k], double(p[k]));
      colors.push_back(srgb_byte_to_linear(m.colors[i][k]));
    }
  }
  std::vector<std::uint32_t> indices;
  for (const auto& t : m.triangles) indices.insert(indices.end(), t.begin(), t.end());

  const int position = add_accessor(
      doc, add_view(doc, positions.data(), positions.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, m.vertices.size());
  doc.accessors[position].minValues = lo;  // required for POSITION
  doc.accessors[position].maxValues = hi;
  const int color = add_accessor(
      doc, add_view(doc, colors.data(), colors.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, m.vertices.size());
  const int index = add_accessor(
      doc, add_view(doc, indices.data(), indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
      TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());

  // Matte and white, so the vertex colours show as they are (the default is fully metallic).
  tinygltf::Material material;
  material.name = "surface";
  material.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 1.0;
  material.doubleSided = true;  // the sensor sees both sides of every surface
  doc.materials.push_back(material);

  tinygltf::Primitive prim;
  prim.attributes["POSITION"] = position;
  prim.attributes["COLOR_0"] = color;
  prim.indices = index;
  prim.material = 0;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = model.source;
  mesh.primitives.push_back(prim);
  doc.meshes.push_back(mesh);
  tinygltf::Node node;
  node.mesh = 0;
  node.name = model.source;
  doc.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  doc.scenes.push_back(scene);
  doc.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&doc, out, /*prettyPrint=*/!binary, binary))
    throw std::runtime_error(model.source + ": glTF writer failed");
  return out.str();
}

}  // namespace kinsim
