#pragma once
/// Mesh files to Models: glTF 2.0 (.gltf/.glb) through tinygltf, with the node hierarchy and
/// animations kept (gltf_import.cpp); every other format, glTF 1.0 included, through assimp
/// with the hierarchy flattened (assimp_import.cpp). Textures are PNG or JPEG.
///
/// libdraco, which assimp links, exports an older tinygltf under the same symbol names, so
/// TinyGLTF::TinyGLTF must precede assimp::assimp on the link line (render/CMakeLists.txt).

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
