/// import_model: picks the importer by extension, then applies the checks every format shares
/// (readable file, degenerate triangles, something left to show).

#include "render/mesh/mesh_import.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>

#include "render/mesh/import_detail.hpp"

namespace kinsim {
namespace mesh_import_detail {

std::string one_line(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else {
      out += c;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  // Importers quote what they could not read, a whole base64 data URI included.
  constexpr std::size_t kMaxCause = 300;
  if (out.size() > kMaxCause) out = out.substr(0, kMaxCause) + " ...";
  return out;
}

void fail(const std::filesystem::path& file, const std::string& cause) {
  throw MeshError(file.string() + ": " + one_line(cause));
}

void warn(std::vector<std::string>* warnings, const std::filesystem::path& file,
          const std::string& what) {
  if (warnings) warnings->push_back(file.string() + ": " + one_line(what));
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace mesh_import_detail

namespace {

namespace fs = std::filesystem;
using namespace mesh_import_detail;

/// Turns the causes importers would report obscurely (or not at all) into clear messages.
void check_readable(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) fail(file, "file not found");
  if (fs::is_directory(file, ec)) fail(file, "is a directory, not a mesh file");
  // FIFOs and devices would block or never end.
  if (!fs::is_regular_file(file, ec)) fail(file, "not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "cannot be opened for reading");
  if (in.peek() == std::char_traits<char>::eof()) fail(file, "file is empty");
}

/// Drops degenerate triangles (with a warning) and the parts they leave empty.
void clean(Model& model, const fs::path& file, std::vector<std::string>* warnings) {
  std::size_t dropped = 0;
  for (ModelPart& part : model.parts) dropped += part.mesh.drop_degenerate();
  if (dropped > 0) {
    warn(warnings, file, "dropped " + std::to_string(dropped) + " degenerate triangles");
  }
  model.parts.erase(std::remove_if(model.parts.begin(), model.parts.end(),
                                   [](const ModelPart& p) { return p.mesh.empty(); }),
                    model.parts.end());
  if (model.parts.empty()) fail(file, "no valid triangles");
}

}  // namespace

Model import_model(const fs::path& file, std::vector<std::string>* warnings) {
  check_readable(file);
  const std::string ext = lower(file.extension().string());
  Model model;
  try {
    if (ext == ".gltf" || ext == ".glb") {
      model = import_gltf(file, warnings);
    } else if (ext == ".ply") {
      model = import_ply(file, warnings);
    } else {
      model = import_assimp(file, warnings);
    }
  } catch (const MeshError&) {
    throw;
  } catch (const std::exception& e) {
    fail(file, e.what());  // e.g. bad_alloc on an absurd element count
  }
  clean(model, file, warnings);
  return model;
}

}  // namespace kinsim
