#include "render/mesh/mesh_import.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <utility>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tiny_gltf.h>
#include <assimp/Importer.hpp>

namespace kinsim {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint32_t kBadIndex = std::numeric_limits<std::uint32_t>::max();

// ---------------------------------------------------------------------------------------------
// Errors, warnings, colours

/// Library messages span lines; MeshError promises one.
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
  return out;
}

[[noreturn]] void fail(const fs::path& file, const std::string& cause) {
  throw MeshError(file.string() + ": " + one_line(cause));
}

void warn(std::vector<std::string>* warnings, const fs::path& file, const std::string& what) {
  if (warnings) warnings->push_back(file.string() + ": " + one_line(what));
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::uint8_t unit_to_byte(double x) {
  if (!std::isfinite(x)) x = 0.0;
  return static_cast<std::uint8_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0));
}

/// glTF factors and vertex colours are linear; Rgb8 and textures hold sRGB-encoded values.
double linear_to_srgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

Rgb8 linear_rgb8(const Eigen::Vector3d& c) {
  return {unit_to_byte(linear_to_srgb(c.x())), unit_to_byte(linear_to_srgb(c.y())),
          unit_to_byte(linear_to_srgb(c.z()))};
}

std::vector<unsigned char> read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ---------------------------------------------------------------------------------------------
// Textures

/// Decoded pixels (1-4 channels, 8 or 16 bits) to RGB8; grey is replicated, alpha dropped.
std::shared_ptr<Texture> texture_from_pixels(int width, int height, int channels, int bits,
                                             const unsigned char* data, std::size_t size) {
  const int bytes = bits / 8;
  if (width <= 0 || height <= 0 || channels < 1 || channels > 4 || (bytes != 1 && bytes != 2)) {
    return nullptr;
  }
  const std::size_t texels = static_cast<std::size_t>(width) * height;
  if (size < texels * channels * bytes) return nullptr;
  auto tex = std::make_shared<Texture>();
  tex->width = width;
  tex->height = height;
  tex->rgb.resize(texels * 3);
  // 16-bit samples are little-endian as stb_image returns them; keep the high byte.
  auto sample = [&](std::size_t i, int c) { return data[(i * channels + c) * bytes + bytes - 1]; };
  for (std::size_t i = 0; i < texels; ++i) {
    for (int c = 0; c < 3; ++c) tex->rgb[i * 3 + c] = sample(i, channels < 3 ? 0 : c);
  }
  return tex;
}

/// PNG, JPEG, BMP, TGA ... through the stb_image decoder tinygltf carries.
std::shared_ptr<Texture> decode_image(const unsigned char* bytes, std::size_t size,
                                      std::string* err) {
  if (size == 0 || size > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    *err = "empty or oversized image";
    return nullptr;
  }
  tinygltf::Image image;
  std::string warn_text;
  if (!tinygltf::LoadImageData(&image, 0, err, &warn_text, 0, 0, bytes, static_cast<int>(size),
                               nullptr)) {
    return nullptr;
  }
  return texture_from_pixels(image.width, image.height, image.component, image.bits,
                             image.image.data(), image.image.size());
}

/// Multiplies an sRGB texture by a linear colour factor (glTF's baseColorFactor).
std::shared_ptr<Texture> tinted(const Texture& src, const Eigen::Vector3d& factor) {
  auto out = std::make_shared<Texture>(src);
  std::array<std::array<std::uint8_t, 256>, 3> lut{};
  for (int c = 0; c < 3; ++c) {
    for (int v = 0; v < 256; ++v) {
      lut[c][v] = unit_to_byte(linear_to_srgb(srgb_to_linear(v / 255.0) * factor[c]));
    }
  }
  for (std::size_t i = 0; i < out->rgb.size(); ++i) out->rgb[i] = lut[i % 3][out->rgb[i]];
  return out;
}

// ---------------------------------------------------------------------------------------------
// glTF through tinygltf

/// One accessor read into doubles (normalized integers mapped to [0, 1] or [-1, 1]).
struct AccessorData {
  std::vector<double> values;
  int components = 0;
  std::size_t count() const { return components > 0 ? values.size() / components : 0; }
};

double read_component(const unsigned char* p, int type, bool normalized) {
  auto load = [p](auto v) {
    std::memcpy(&v, p, sizeof(v));
    return v;
  };
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return load(float{});
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return load(double{});
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = load(std::int8_t{});
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const double v = load(std::uint8_t{});
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double v = load(std::int16_t{});
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double v = load(std::uint16_t{});
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT:
      return load(std::int32_t{});
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      const double v = load(std::uint32_t{});
      return normalized ? v / 4294967295.0 : v;
    }
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

/// Reads glTF data for one file, checking every index and byte range, since a malformed file
/// must end in MeshError rather than an out-of-bounds read.
class GltfReader {
 public:
  GltfReader(const tinygltf::Model& gltf, const fs::path& file, std::vector<std::string>* warnings)
      : gltf_(gltf), file_(file), warnings_(warnings) {}

  Model read();

 private:
  struct Material {
    Eigen::Vector3d factor = Eigen::Vector3d::Ones();
    std::shared_ptr<const Texture> texture;
    int tex_coord = 0;
  };

  AccessorData accessor(int index) const;
  void read_view(int view_index, std::size_t offset, std::size_t count, int components, int type,
                 bool normalized, double* out) const;
  std::vector<int> root_nodes() const;
  void read_nodes(Model& model);
  ModelNode node_transform(const tinygltf::Node& node) const;
  void read_parts(Model& model);
  const std::vector<TriangleMesh>& mesh(int index);
  std::optional<TriangleMesh> primitive(const tinygltf::Primitive& prim, const std::string& where);
  std::vector<std::uint32_t> triangle_indices(const tinygltf::Primitive& prim, std::size_t n,
                                              const std::string& where) const;
  Material material(int index);
  std::shared_ptr<const Texture> texture(int index, const Eigen::Vector3d& factor);
  void read_animations(Model& model);
  void read_channel(const tinygltf::Animation& anim, const tinygltf::AnimationChannel& ch,
                    Model& model);
  void check_extensions() const;
  void warn(const std::string& what) const { kinsim::warn(warnings_, file_, what); }
  [[noreturn]] void fail(const std::string& cause) const { kinsim::fail(file_, cause); }

  const tinygltf::Model& gltf_;
  const fs::path& file_;
  std::vector<std::string>* warnings_;
  std::vector<int> node_map_;  ///< glTF node -> Model::nodes index, -1 outside the scene
  std::map<int, std::vector<TriangleMesh>> meshes_;
  std::map<std::pair<int, std::array<double, 3>>, std::shared_ptr<const Texture>> textures_;
  bool cubic_warned_ = false;
};

void GltfReader::read_view(int view_index, std::size_t offset, std::size_t count, int components,
                           int type, bool normalized, double* out) const {
  if (view_index < 0 || static_cast<std::size_t>(view_index) >= gltf_.bufferViews.size()) {
    fail("bufferView " + std::to_string(view_index) + " does not exist");
  }
  const tinygltf::BufferView& view = gltf_.bufferViews[view_index];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= gltf_.buffers.size()) {
    fail("bufferView " + std::to_string(view_index) + " names a missing buffer");
  }
  const std::vector<unsigned char>& data = gltf_.buffers[view.buffer].data;
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(type));
  if (size <= 0) fail("unsupported component type " + std::to_string(type));
  const std::size_t element = static_cast<std::size_t>(size) * components;
  const std::size_t stride = view.byteStride ? view.byteStride : element;
  const std::size_t end = view.byteOffset + view.byteLength;
  if (count == 0) return;
  const bool fits = end <= data.size() && end >= view.byteOffset && offset <= view.byteLength &&
                    element <= end - view.byteOffset - offset &&
                    (count - 1) <= (end - view.byteOffset - offset - element) / stride;
  if (!fits) fail("bufferView " + std::to_string(view_index) + " overruns its buffer");
  const unsigned char* base = data.data() + view.byteOffset + offset;
  for (std::size_t i = 0; i < count; ++i) {
    for (int c = 0; c < components; ++c) {
      out[i * components + c] = read_component(base + i * stride + c * size, type, normalized);
    }
  }
}

AccessorData GltfReader::accessor(int index) const {
  if (index < 0 || static_cast<std::size_t>(index) >= gltf_.accessors.size()) {
    fail("accessor " + std::to_string(index) + " does not exist");
  }
  const tinygltf::Accessor& acc = gltf_.accessors[index];
  AccessorData out;
  out.components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type));
  if (out.components <= 0) fail("accessor " + std::to_string(index) + " has an unknown type");
  // The size check keeps a hostile count from allocating before the range check rejects it.
  if (acc.count > (std::size_t{1} << 32)) fail("accessor " + std::to_string(index) + " too big");
  out.values.assign(acc.count * out.components, 0.0);
  if (acc.bufferView >= 0) {
    read_view(acc.bufferView, acc.byteOffset, acc.count, out.components, acc.componentType,
              acc.normalized, out.values.data());
  }
  if (acc.sparse.isSparse && acc.sparse.count > 0) {
    const std::size_t n = static_cast<std::size_t>(acc.sparse.count);
    std::vector<double> idx(n);
    std::vector<double> val(n * out.components);
    read_view(acc.sparse.indices.bufferView, acc.sparse.indices.byteOffset, n, 1,
              acc.sparse.indices.componentType, false, idx.data());
    read_view(acc.sparse.values.bufferView, acc.sparse.values.byteOffset, n, out.components,
              acc.componentType, acc.normalized, val.data());
    for (std::size_t i = 0; i < n; ++i) {
      if (!(idx[i] >= 0.0 && idx[i] < static_cast<double>(acc.count))) {
        fail("accessor " + std::to_string(index) + " has a sparse index out of range");
      }
      std::copy_n(val.begin() + i * out.components, out.components,
                  out.values.begin() + static_cast<std::size_t>(idx[i]) * out.components);
    }
  }
  return out;
}

void GltfReader::check_extensions() const {
  for (const std::string& ext : gltf_.extensionsRequired) {
    if (ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression") {
      fail("requires unsupported extension " + ext);
    }
  }
}

std::vector<int> GltfReader::root_nodes() const {
  int scene = gltf_.defaultScene;
  if (scene < 0 || static_cast<std::size_t>(scene) >= gltf_.scenes.size()) {
    scene = gltf_.scenes.empty() ? -1 : 0;
  }
  if (scene >= 0) return gltf_.scenes[scene].nodes;
  // No scene at all: show every node that is nobody's child.
  warn("no scene defined; using every root node");
  std::vector<bool> is_child(gltf_.nodes.size(), false);
  for (const tinygltf::Node& n : gltf_.nodes) {
    for (int c : n.children) {
      if (c >= 0 && static_cast<std::size_t>(c) < is_child.size()) is_child[c] = true;
    }
  }
  std::vector<int> roots;
  for (std::size_t i = 0; i < gltf_.nodes.size(); ++i) {
    if (!is_child[i]) roots.push_back(static_cast<int>(i));
  }
  return roots;
}

ModelNode GltfReader::node_transform(const tinygltf::Node& node) const {
  ModelNode out;
  if (node.matrix.size() == 16) {
    Eigen::Matrix4d m;
    for (int i = 0; i < 16; ++i) m(i % 4, i / 4) = node.matrix[i];  // column-major
    const Eigen::Matrix3d l = m.topLeftCorner<3, 3>();
    Eigen::Vector3d s(l.col(0).norm(), l.col(1).norm(), l.col(2).norm());
    if (l.determinant() < 0.0) s.x() = -s.x();
    out.translation = m.topRightCorner<3, 1>();
    out.scale = s;
    if (s.cwiseAbs().minCoeff() > 0.0) {  // a zero scale leaves the rotation undefined
      const Eigen::Matrix3d r = l * s.cwiseInverse().asDiagonal();
      out.rotation = Eigen::Quaterniond(r).normalized();
      if (!(r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-4)) {
        warn("node matrix with shear approximated by translation, rotation and scale");
      }
    }
    return out;
  }
  if (node.translation.size() == 3) {
    out.translation = {node.translation[0], node.translation[1], node.translation[2]};
  }
  if (node.rotation.size() == 4) {
    out.rotation =
        Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2])
            .normalized();
  }
  if (node.scale.size() == 3) out.scale = {node.scale[0], node.scale[1], node.scale[2]};
  return out;
}

void GltfReader::read_nodes(Model& model) {
  node_map_.assign(gltf_.nodes.size(), -1);
  // Depth-first with an explicit stack (no recursion limit) stores parents before children.
  std::vector<std::pair<int, int>> stack;  // (glTF node, parent in Model::nodes)
  const std::vector<int> roots = root_nodes();
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, -1);
  while (!stack.empty()) {
    const auto [index, parent] = stack.back();
    stack.pop_back();
    if (index < 0 || static_cast<std::size_t>(index) >= gltf_.nodes.size()) {
      fail("node " + std::to_string(index) + " does not exist");
    }
    if (node_map_[index] >= 0) {
      fail("node " + std::to_string(index) + " is reached twice (cyclic or shared hierarchy)");
    }
    const tinygltf::Node& node = gltf_.nodes[index];
    ModelNode out = node_transform(node);
    out.parent = parent;
    node_map_[index] = static_cast<int>(model.nodes.size());
    model.nodes.push_back(out);
    for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) {
      stack.emplace_back(*c, node_map_[index]);
    }
  }
}

std::vector<std::uint32_t> GltfReader::triangle_indices(const tinygltf::Primitive& prim,
                                                        std::size_t n,
                                                        const std::string& where) const {
  std::vector<std::uint32_t> idx;
  if (prim.indices < 0) {
    idx.resize(n);
    for (std::size_t i = 0; i < n; ++i) idx[i] = static_cast<std::uint32_t>(i);
    return idx;
  }
  const AccessorData a = accessor(prim.indices);
  if (a.components != 1) fail(where + ": indices are not scalars");
  idx.reserve(a.values.size());
  for (double v : a.values) {
    const bool ok = v >= 0.0 && v < static_cast<double>(kBadIndex) && v == std::floor(v);
    idx.push_back(ok ? static_cast<std::uint32_t>(v) : kBadIndex);  // dropped later
  }
  return idx;
}

std::shared_ptr<const Texture> GltfReader::texture(int index, const Eigen::Vector3d& factor) {
  if (index < 0 || static_cast<std::size_t>(index) >= gltf_.textures.size()) return nullptr;
  const int source = gltf_.textures[index].source;
  if (source < 0 || static_cast<std::size_t>(source) >= gltf_.images.size()) {
    warn("texture " + std::to_string(index) + " has no image; using the base colour");
    return nullptr;
  }
  const auto key =
      std::make_pair(source, std::array<double, 3>{factor.x(), factor.y(), factor.z()});
  if (auto it = textures_.find(key); it != textures_.end()) return it->second;
  const tinygltf::Image& img = gltf_.images[source];
  std::shared_ptr<Texture> tex = texture_from_pixels(img.width, img.height, img.component, img.bits,
                                                     img.image.data(), img.image.size());
  if (!tex) {
    warn("image " + std::to_string(source) + " could not be decoded; using the base colour");
  } else if (factor != Eigen::Vector3d::Ones()) {
    tex = tinted(*tex, factor);
  }
  textures_[key] = tex;
  return tex;
}

GltfReader::Material GltfReader::material(int index) {
  Material out;
  if (index < 0 || static_cast<std::size_t>(index) >= gltf_.materials.size()) return out;
  const tinygltf::PbrMetallicRoughness& pbr = gltf_.materials[index].pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() >= 3) {
    out.factor = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]};
  }
  out.texture = texture(pbr.baseColorTexture.index, out.factor);
  out.tex_coord = std::max(0, pbr.baseColorTexture.texCoord);
  return out;
}

std::optional<TriangleMesh> GltfReader::primitive(const tinygltf::Primitive& prim,
                                                  const std::string& where) {
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    warn(where + ": primitive mode " + std::to_string(mode) + " (points or lines) skipped");
    return std::nullopt;
  }
  const auto pos = prim.attributes.find("POSITION");
  if (pos == prim.attributes.end()) {
    warn(where + ": no POSITION attribute; skipped");
    return std::nullopt;
  }
  const AccessorData p = accessor(pos->second);
  if (p.components != 3) fail(where + ": POSITION is not a vec3");
  const std::size_t n = p.count();
  TriangleMesh mesh;
  mesh.vertices.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    mesh.vertices.emplace_back(static_cast<float>(p.values[3 * i]),
                               static_cast<float>(p.values[3 * i + 1]),
                               static_cast<float>(p.values[3 * i + 2]));
  }
  const std::vector<std::uint32_t> idx = triangle_indices(prim, n, where);
  // Strip and fan orders as the glTF specification lists them.
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
      mesh.triangles.push_back({idx[i], idx[i + 1], idx[i + 2]});
    }
  } else {
    for (std::size_t i = 0; i + 2 < idx.size(); ++i) {
      if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        mesh.triangles.push_back({idx[i + 1], idx[i + 2], idx[0]});
      } else if (i % 2 == 0) {
        mesh.triangles.push_back({idx[i], idx[i + 1], idx[i + 2]});
      } else {
        mesh.triangles.push_back({idx[i], idx[i + 2], idx[i + 1]});
      }
    }
  }
  const Material mat = material(prim.material);
  mesh.base_color = linear_rgb8(mat.factor);
  const auto uv = prim.attributes.find("TEXCOORD_" + std::to_string(mat.tex_coord));
  if (uv != prim.attributes.end()) {
    const AccessorData t = accessor(uv->second);
    if (t.components == 2 && t.count() == n) {
      for (std::size_t i = 0; i < n; ++i) {
        mesh.uvs.emplace_back(static_cast<float>(t.values[2 * i]),
                              static_cast<float>(t.values[2 * i + 1]));
      }
    } else {
      warn(where + ": texture coordinates do not match the vertices; ignored");
    }
  }
  if (!mesh.uvs.empty()) mesh.texture = mat.texture;
  const auto col = prim.attributes.find("COLOR_0");
  if (col != prim.attributes.end()) {
    const AccessorData c = accessor(col->second);
    if ((c.components == 3 || c.components == 4) && c.count() == n) {
      for (std::size_t i = 0; i < n; ++i) {
        const double* v = &c.values[i * c.components];
        mesh.colors.push_back(
            linear_rgb8(Eigen::Vector3d(v[0], v[1], v[2]).cwiseProduct(mat.factor)));
      }
    } else {
      warn(where + ": COLOR_0 does not match the vertices; ignored");
    }
  }
  if (!prim.targets.empty()) warn(where + ": morph targets ignored");
  return mesh;
}

const std::vector<TriangleMesh>& GltfReader::mesh(int index) {
  if (auto it = meshes_.find(index); it != meshes_.end()) return it->second;
  if (index < 0 || static_cast<std::size_t>(index) >= gltf_.meshes.size()) {
    fail("mesh " + std::to_string(index) + " does not exist");
  }
  std::vector<TriangleMesh> out;
  const tinygltf::Mesh& m = gltf_.meshes[index];
  for (std::size_t p = 0; p < m.primitives.size(); ++p) {
    const std::string where = "mesh " + std::to_string(index) + " primitive " + std::to_string(p);
    if (auto mesh = primitive(m.primitives[p], where)) out.push_back(std::move(*mesh));
  }
  return meshes_[index] = std::move(out);
}

void GltfReader::read_parts(Model& model) {
  for (std::size_t g = 0; g < gltf_.nodes.size(); ++g) {
    const int node = node_map_[g];
    if (node < 0 || gltf_.nodes[g].mesh < 0) continue;
    for (const TriangleMesh& m : mesh(gltf_.nodes[g].mesh)) {
      ModelPart part;
      part.mesh = m;
      part.node = node;
      model.parts.push_back(std::move(part));
    }
  }
  if (!gltf_.skins.empty()) warn("skins ignored; skinned meshes stay in their bind pose");
}

void GltfReader::read_channel(const tinygltf::Animation& anim, const tinygltf::AnimationChannel& ch,
                              Model& model) {
  const std::string where = "animation '" + anim.name + "'";
  if (ch.target_node < 0 || static_cast<std::size_t>(ch.target_node) >= node_map_.size() ||
      node_map_[ch.target_node] < 0) {
    return;  // a node outside the shown scene
  }
  if (ch.target_path == "weights") {
    warn(where + ": morph weight channel ignored");
    return;
  }
  const int width = ch.target_path == "rotation" ? 4 : 3;
  if (ch.target_path != "translation" && ch.target_path != "rotation" &&
      ch.target_path != "scale") {
    warn(where + ": unknown channel path '" + ch.target_path + "' ignored");
    return;
  }
  if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= anim.samplers.size()) {
    fail(where + ": channel names a missing sampler");
  }
  const tinygltf::AnimationSampler& s = anim.samplers[ch.sampler];
  const AccessorData in = accessor(s.input);
  const AccessorData outd = accessor(s.output);
  const bool cubic = s.interpolation == "CUBICSPLINE";
  if (cubic && !cubic_warned_) {
    warn(where + ": CUBICSPLINE keys interpolated linearly");
    cubic_warned_ = true;
  }
  if (in.components != 1 || outd.components != width) {
    warn(where + ": channel with unexpected accessor types ignored");
    return;
  }
  // Cubic-spline outputs hold (in-tangent, value, out-tangent) per key; keep the value.
  const std::size_t stride = cubic ? 3 : 1;
  const std::size_t keys = std::min(in.count(), outd.count() / stride);
  if (keys != in.count() || keys * stride != outd.count()) {
    warn(where + ": key times and values differ in number; extra keys ignored");
  }
  const std::vector<double> times(in.values.begin(), in.values.begin() + keys);
  if (keys == 0 || !std::is_sorted(times.begin(), times.end())) {
    warn(where + ": channel without increasing key times ignored");
    return;
  }
  NodeAnimation& a = model.nodes[node_map_[ch.target_node]].animation;
  const auto interp = s.interpolation == "STEP" ? NodeAnimation::Interpolation::kStep
                                                : NodeAnimation::Interpolation::kLinear;
  auto value = [&](std::size_t k) { return &outd.values[(k * stride + (cubic ? 1 : 0)) * width]; };
  std::vector<double>* dst_times = ch.target_path == "translation" ? &a.translation_times
                                   : ch.target_path == "rotation"  ? &a.rotation_times
                                                                   : &a.scale_times;
  if (!dst_times->empty()) {
    warn(where + ": node already has a " + ch.target_path + " channel; keeping the first");
    return;
  }
  *dst_times = times;
  for (std::size_t k = 0; k < keys; ++k) {
    const double* v = value(k);
    if (ch.target_path == "rotation") {
      a.rotations.push_back(Eigen::Quaterniond(v[3], v[0], v[1], v[2]).normalized());
    } else {
      (ch.target_path == "translation" ? a.translations : a.scales).emplace_back(v[0], v[1], v[2]);
    }
  }
  if (ch.target_path == "translation") a.translation_interp = interp;
  if (ch.target_path == "rotation") a.rotation_interp = interp;
  if (ch.target_path == "scale") a.scale_interp = interp;
}

void GltfReader::read_animations(Model& model) {
  for (const tinygltf::Animation& anim : gltf_.animations) {
    for (const tinygltf::AnimationChannel& ch : anim.channels) read_channel(anim, ch, model);
  }
}

Model GltfReader::read() {
  check_extensions();
  Model model;
  model.source = file_.string();
  // glTF is y-up; +90 deg about x takes (x, y, z) to (x, -z, y), i.e. +y to +z.
  model.root = Eigen::AngleAxisd(kPi / 2.0, Eigen::Vector3d::UnitX());
  read_nodes(model);
  read_parts(model);
  read_animations(model);
  return model;
}

Model import_gltf(const fs::path& file, std::vector<std::string>* warnings) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model gltf;
  std::string err;
  std::string warn_text;
  const bool binary = lower(file.extension().string()) == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&gltf, &err, &warn_text, file.string())
                         : loader.LoadASCIIFromFile(&gltf, &err, &warn_text, file.string());
  if (!ok) fail(file, err.empty() ? "not a valid glTF file" : err);
  if (!warn_text.empty()) warn(warnings, file, warn_text);
  return GltfReader(gltf, file, warnings).read();
}

// ---------------------------------------------------------------------------------------------
// Everything else through assimp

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

/// Loads assimp texture references: "*N" embedded ones, else files next to the mesh.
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
    std::string rel = ref;
    std::replace(rel.begin(), rel.end(), '\\', '/');
    const fs::path dir = file_.parent_path();
    for (const fs::path& p : {dir / rel, dir / fs::path(rel).filename(), fs::path(rel)}) {
      std::error_code ec;
      if (!fs::is_regular_file(p, ec)) continue;
      const std::vector<unsigned char> bytes = read_bytes(p);
      return decode_image(bytes.data(), bytes.size(), err);
    }
    *err = "file not found";
    return nullptr;
  }

  static std::shared_ptr<const Texture> embedded(const aiTexture& t, std::string* err) {
    if (t.mHeight == 0) {  // compressed (PNG, JPEG ...) of mWidth bytes
      return decode_image(reinterpret_cast<const unsigned char*>(t.pcData), t.mWidth, err);
    }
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

Model import_assimp(const fs::path& file, std::vector<std::string>* warnings) {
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

void check_readable(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) fail(file, "file not found");
  if (fs::is_directory(file, ec)) fail(file, "is a directory, not a mesh file");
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
    model = (ext == ".gltf" || ext == ".glb") ? import_gltf(file, warnings)
                                              : import_assimp(file, warnings);
  } catch (const MeshError&) {
    throw;
  } catch (const std::exception& e) {
    fail(file, e.what());  // e.g. bad_alloc on an absurd element count
  }
  clean(model, file, warnings);
  return model;
}

}  // namespace kinsim
