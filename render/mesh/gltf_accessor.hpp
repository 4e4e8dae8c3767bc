#pragma once
/// Typed, range-checked reads from a tinygltf document. tinygltf parses indices and byte
/// ranges but checks few of them, so every lookup here is checked and a malformed file ends in
/// MeshError, never in an out-of-bounds read. Private to render/mesh.

#include <filesystem>
#include <string>
#include <vector>

#include "render/mesh/import_detail.hpp"

namespace tinygltf {
class Model;
}

namespace kinsim::mesh_import_detail {

/// `list[index]`, or MeshError "<file>: <what> <index> does not exist".
template <typename T>
const T& gltf_item(const std::vector<T>& list, int index, const char* what,
                   const std::filesystem::path& file) {
  if (index < 0 || static_cast<std::size_t>(index) >= list.size()) {
    fail(file, std::string(what) + " " + std::to_string(index) + " does not exist");
  }
  return list[static_cast<std::size_t>(index)];
}

/// One accessor's elements as doubles, `components` per element; normalized integers are
/// mapped to [0, 1] or [-1, 1] as the glTF specification defines, others keep their value.
struct GltfAccessor {
  std::vector<double> values;
  int components = 0;
  std::size_t count() const { return components > 0 ? values.size() / components : 0; }
};

/// Reads accessor `index` of `doc`, honouring byteStride, sparse substitution and every glTF 2.0
/// component type. MeshError (naming `file`) for missing objects or data that does not fit.
GltfAccessor read_gltf_accessor(const tinygltf::Model& doc, int index,
                                const std::filesystem::path& file);

}  // namespace kinsim::mesh_import_detail
