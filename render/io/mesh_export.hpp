#pragma once
/// Models to the mesh files other tools open: glTF 2.0 binary (.glb) or JSON with an embedded
/// buffer (.gltf) written through tinygltf, Wavefront OBJ (.obj, colours as the common
/// "v x y z r g b" extension) and binary PLY (.ply, uchar vertex colours). Every part is placed
/// at time 0 and merged into one coloured mesh; textures are not carried. Writes are atomic.

#include <filesystem>
#include <string>

#include "render/mesh/model.hpp"

namespace kinsim {

/// A model's parts at time 0 in the model frame, merged, one colour per vertex (the part's
/// vertex colours, else its base colour).
TriangleMesh merged_mesh(const Model& model);

/// Writes by extension (.glb, .gltf, .obj, .ply); throws std::runtime_error naming the file
/// for any other extension or a failed write.
void write_model_file(const std::filesystem::path& file, const Model& model);

/// The glTF 2.0 document: y up as glTF requires (the importer turns it back to z up), linear
/// COLOR_0, a matte material. `binary`: GLB container, else JSON with a data-URI buffer.
std::string model_gltf_bytes(const Model& model, bool binary);
std::string model_obj_text(const Model& model);
std::string model_ply_bytes(const Model& model);

}  // namespace kinsim
