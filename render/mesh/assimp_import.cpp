/// assimp scenes to Models: every format assimp reads except glTF 2.0, with the hierarchy
/// pre-transformed into the vertices (the formats it serves are mostly static meshes).

#include <algorithm>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "render/mesh/import_detail.hpp"
#include "render/mesh/texture_decode.hpp"

namespace kinsim::mesh_import_detail {
namespace {

namespace fs = std::filesystem;

/// Reads a numeric metadata entry whatever integer or float type the importer stored.
std::optional<double> metadata_number(const aiMetadata* meta, const char* key) {
  if (!meta) return std::nullopt;
  if (std::int32_t v; meta->Get(key, v)) return v;
  if (std::uint64_t v; meta->Get(key, v)) return static_cast<double>(v);
  if (float v; meta->Get(key, v)) return v;
  if (double v; meta->Get(key, v)) return v;
  return std::nullopt;
}

/// The turn that puts the file's declared up axis on +z. Collada files come out of assimp
/// already converted to y-up; other formats declare their axis through UpAxis metadata (FBX).
/// Files without a declaration (OBJ, PLY, STL ...) are taken as they are.
Eigen::Affine3d assimp_root(const aiScene* scene, const fs::path& file) {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (lower(file.extension().string()) == ".dae") {
    up = Eigen::Vector3d::UnitY();
  } else if (const auto axis = metadata_number(scene->mMetaData, "UpAxis")) {
    const int a = static_cast<int>(*axis);
    const double sign = metadata_number(scene->mMetaData, "UpAxisSign").value_or(1.0) < 0 ? -1 : 1;
    if (a >= 0 && a <= 2) up = sign * Eigen::Vector3d::Unit(a);
  }
  return Eigen::Affine3d(Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitZ()));
}

/// Loads assimp texture references: "*N" embedded ones, else files next to the mesh. Each
/// reference is decoded once however many meshes share it.
class AssimpTextures {
 public:
  AssimpTextures(const aiScene* scene, const fs::path& file, std::vector<std::string>* warnings)
      : scene_(scene), file_(file), warnings_(warnings) {}

  std::shared_ptr<const Texture> get(const aiMaterial* mat) {
    aiString path;
    if (mat->GetTexture(aiTextureType_DIFFUSE, 0, &path) != AI_SUCCESS &&
        mat->GetTexture(aiTextureType_BASE_COLOR, 0, &path) != AI_SUCCESS) {
      return nullptr;
    }
    const std::string key = path.C_Str();
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;
    std::string err;
    std::shared_ptr<const Texture> tex = load(key, &err);
    if (!tex) warn(warnings_, file_, "texture '" + key + "': " + err + "; using the colour");
    return cache_[key] = tex;
  }

 private:
  std::shared_ptr<const Texture> load(const std::string& ref, std::string* err) const {
    if (const aiTexture* t = scene_->GetEmbeddedTexture(ref.c_str())) return embedded(*t, err);
    // Files written on Windows name their textures with backslashes (".\\wood.jpg").
    std::string rel = ref;
    std::replace(rel.begin(), rel.end(), '\\', '/');
    const fs::path dir = file_.parent_path();
    for (const fs::path& p : {dir / rel, dir / fs::path(rel).filename(), fs::path(rel)}) {
      std::error_code ec;
      if (fs::is_regular_file(p, ec)) return load_texture(p, err);
    }
    *err = "file not found";
    return nullptr;
  }

  static std::shared_ptr<const Texture> embedded(const aiTexture& t, std::string* err) {
    if (t.mHeight == 0) {  // compressed (PNG, JPEG ...) of mWidth bytes
      return decode_texture(reinterpret_cast<const unsigned char*>(t.pcData), t.mWidth, err);
    }
    // Uncompressed aiTexels are BGRA structs; copy the channels by name, not by offset.
    auto tex = std::make_shared<Texture>();
    tex->width = static_cast<int>(t.mWidth);
    tex->height = static_cast<int>(t.mHeight);
    const std::size_t n = static_cast<std::size_t>(t.mWidth) * t.mHeight;
    tex->rgb.resize(n * 3);
    for (std::size_t i = 0; i < n; ++i) {
      tex->rgb[3 * i] = t.pcData[i].r;
      tex->rgb[3 * i + 1] = t.pcData[i].g;
      tex->rgb[3 * i + 2] = t.pcData[i].b;
    }
    return tex;
  }

  const aiScene* scene_;
  const fs::path& file_;
  std::vector<std::string>* warnings_;
  std::map<std::string, std::shared_ptr<const Texture>> cache_;
};

Rgb8 assimp_colour(const aiColor4D& c) {
  return {unit_to_byte(c.r), unit_to_byte(c.g), unit_to_byte(c.b)};
}

TriangleMesh assimp_mesh(const aiMesh& in, const aiScene* scene, AssimpTextures& textures) {
  TriangleMesh mesh;
  const std::size_t n = in.mNumVertices;
  mesh.vertices.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    mesh.vertices.emplace_back(in.mVertices[i].x, in.mVertices[i].y, in.mVertices[i].z);
  }
  for (unsigned f = 0; f < in.mNumFaces; ++f) {
    const aiFace& face = in.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines
    mesh.triangles.push_back({face.mIndices[0], face.mIndices[1], face.mIndices[2]});
  }
  if (in.HasTextureCoords(0)) {
    for (std::size_t i = 0; i < n; ++i) {
      mesh.uvs.emplace_back(in.mTextureCoords[0][i].x, in.mTextureCoords[0][i].y);
    }
  }
  if (in.HasVertexColors(0)) {
    for (std::size_t i = 0; i < n; ++i) mesh.colors.push_back(assimp_colour(in.mColors[0][i]));
  }
  if (in.mMaterialIndex < scene->mNumMaterials) {
    const aiMaterial* mat = scene->mMaterials[in.mMaterialIndex];
    aiColor4D diffuse;
    if (mat->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS ||
        mat->Get(AI_MATKEY_BASE_COLOR, diffuse) == AI_SUCCESS) {
      mesh.base_color = assimp_colour(diffuse);
    }
    if (!mesh.uvs.empty()) mesh.texture = textures.get(mat);
  }
  return mesh;
}

/// Reads the next token of an OFF file, skipping '#' comments to the end of their line.
bool off_token(std::istream& in, std::string& token) {
  while (in >> token) {
    if (token[0] != '#') return true;
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return false;
}

/// Assimp's OFF reader reserves whatever the header's counts ask for, so a corrupt count costs
/// gigabytes before it fails, and it quietly keeps faces whose indices point past the vertices.
/// ASCII OFF (with or without its "OFF" line) is checked first: counts against the file size
/// (each vertex line holds at least 6 bytes and each face line 8), then every face's indices
/// against the vertex count.
void check_off(const fs::path& file) {
  std::ifstream in(file);
  std::string token;
  if (!off_token(in, token)) return;
  double vertices = 0.0, faces = 0.0;
  std::string v, f;
  if (token.find("OFF") != std::string::npos) {
    if (token.find("BINARY") != std::string::npos) return;
    if (token.size() > 3 && token.compare(token.size() - 3, 3, "OFF") != 0) return;
    if (!off_token(in, v)) return;  // let assimp report it
  } else {
    v = token;  // assimp also reads an OFF file without its "OFF" line: counts come first
  }
  if (!off_token(in, f)) return;
  try {
    vertices = std::stod(v);
    faces = std::stod(f);
  } catch (const std::exception&) {
    fail(file, "bad OFF counts '" + v + " " + f + "'");
  }
  std::error_code ec;
  const double size = static_cast<double>(fs::file_size(file, ec));
  if (!(vertices >= 0 && faces >= 0) || (!ec && 6.0 * vertices + 8.0 * faces > size)) {
    fail(file,
         "header declares " + v + " vertices and " + f + " faces, more than the file can hold");
  }
  in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');  // the edge count, if any
  std::string line;
  for (double i = 0; i < vertices;) {
    if (!std::getline(in, line)) fail(file, "file ends inside the vertices");
    std::istringstream row(line);
    if (off_token(row, token)) ++i;  // blank and comment lines hold no vertex
  }
  for (double i = 0; i < faces;) {
    if (!std::getline(in, line)) fail(file, "file ends inside the faces");
    std::istringstream row(line);
    long long n = 0, index = 0;
    if (!off_token(row, token)) continue;
    n = std::atoll(token.c_str());
    for (long long k = 0; k < n; ++k) {
      if (!(row >> index) || index < 0 || static_cast<double>(index) >= vertices) {
        fail(file, "face " + std::to_string(static_cast<long long>(i)) +
                       ": vertex index out of range or missing (" + v + " vertices)");
      }
    }
    ++i;
  }
}

}  // namespace

Model import_assimp(const fs::path& file, std::vector<std::string>* warnings) {
  if (lower(file.extension().string()) == ".off") check_off(file);
  Assimp::Importer importer;
  // Points and lines have no surface to see; let SortByPType drop them.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // FlipUVs turns the formats' bottom-left uv origin into Texture's top-left one.
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_SortByPType | aiProcess_PreTransformVertices |
                         aiProcess_ValidateDataStructure | aiProcess_FlipUVs;
  const aiScene* scene = importer.ReadFile(file.string(), flags);
  if (!scene) {
    const std::string err = importer.GetErrorString();
    fail(file, err.empty() ? "assimp could not read the file" : err);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->HasMeshes()) {
    fail(file, "incomplete scene: no triangle meshes");
  }
  Model model;
  model.source = file.string();
  model.root = assimp_root(scene, file);
  AssimpTextures textures(scene, file, warnings);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    ModelPart part;
    part.mesh = assimp_mesh(*scene->mMeshes[m], scene, textures);
    model.parts.push_back(std::move(part));
  }
  return model;
}

}  // namespace kinsim::mesh_import_detail
