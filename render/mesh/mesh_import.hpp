#pragma once
/// Mesh files to Models: glTF 2.0 (.gltf/.glb) through a built-in reader on nlohmann json
/// (hierarchy and animations kept), every other format through assimp (hierarchy flattened).
/// tinygltf is not used: libdraco, which assimp links, exports its own incompatible tinygltf
/// symbols and wins symbol resolution, so tinygltf calls would run draco's copy.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/mesh/model.hpp"

namespace kinsim {

/// A mesh file that cannot be used: the message names the file and the cause.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Loads `file` and converts it to the world's conventions: glTF's y-up assets (and assimp
/// formats that declare y-up) are turned z-up by Model::root; units stay the file's (metres
/// for glTF). Degenerate and non-finite triangles are dropped and reported in `warnings`.
/// Throws MeshError for missing, unreadable, malformed or empty files.
Model import_model(const std::filesystem::path& file, std::vector<std::string>* warnings = nullptr);

}  // namespace kinsim
