/// glTF 2.0 to Models through tinygltf. tinygltf parses the file, loads buffers and decodes
/// images, but checks few indices and no byte ranges; every index and range is checked here, so
/// a malformed file ends in MeshError, never in an out-of-bounds read.

#include <algorithm>
#include <array>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include "render/mesh/gltf_accessor.hpp"
#include "render/mesh/import_detail.hpp"
#include "render/mesh/texture_decode.hpp"

namespace kinsim::mesh_import_detail {
namespace {

namespace fs = std::filesystem;

constexpr std::uint32_t kBadIndex = std::numeric_limits<std::uint32_t>::max();

/// Required extensions that compress the geometry or images beyond what is read here.
bool unreadable_extension(const std::string& ext) {
  return ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression" ||
         ext == "KHR_texture_basisu" || ext == "EXT_texture_webp";
}

/// What the image loader learnt while tinygltf parsed the file.
struct ImageLoad {
  const tinygltf::Model* doc = nullptr;  ///< buffers and views are parsed before images
  std::map<int, std::string> failures;   ///< image index -> why it has no pixels
};

/// tinygltf's loader, made safe and lenient: tinygltf passes a GLB image's bufferView bytes
/// without checking them against the buffer, and fails the whole file when an image does not
/// decode. A missing or undecodable image should cost the texture, not the geometry.
bool load_image(tinygltf::Image* image, const int index, std::string* err, std::string* warn,
                int width, int height, const unsigned char* bytes, int size, void* user) {
  auto* state = static_cast<ImageLoad*>(user);
  if (image->bufferView >= 0) {
    const tinygltf::BufferView& v = state->doc->bufferViews.at(image->bufferView);
    const std::size_t have = state->doc->buffers.at(v.buffer).data.size();
    if (v.byteOffset > have || v.byteLength > have - v.byteOffset) {
      *err += "image " + std::to_string(index) + ": bufferView overruns its buffer\n";
      return false;
    }
  }
  std::string cause;
  if (!tinygltf::LoadImageData(image, index, &cause, warn, width, height, bytes, size, nullptr)) {
    state->failures[index] = cause.empty() ? "cannot be decoded" : one_line(cause);
  }
  return true;
}

/// Reads a tinygltf document into a Model.
class GltfReader {
 public:
  GltfReader(const tinygltf::Model& doc, const fs::path& file, std::vector<std::string>* warnings,
             const std::map<int, std::string>& image_failures)
      : doc_(doc), file_(file), warnings_(warnings), image_failures_(image_failures) {}

  Model read();

 private:
  struct Material {
    Eigen::Vector3d factor = Eigen::Vector3d::Ones();
    std::shared_ptr<const Texture> texture;
    int tex_coord = 0;
  };

  template <typename T>
  const T& item(const std::vector<T>& list, int index, const char* what) const {
    return gltf_item(list, index, what, file_);
  }
  GltfAccessor accessor(int index) const { return read_gltf_accessor(doc_, index, file_); }

  void check_extensions() const;
  std::vector<int> root_nodes() const;
  void read_nodes(Model& model);
  ModelNode node_transform(const tinygltf::Node& node, int index) const;
  void read_parts(Model& model);
  const std::vector<TriangleMesh>& mesh(int index);
  std::optional<TriangleMesh> primitive(const tinygltf::Primitive& prim, const std::string& where);
  std::vector<std::uint32_t> triangle_indices(const tinygltf::Primitive& prim, std::size_t n,
                                              const std::string& where) const;
  void add_attributes(const tinygltf::Primitive& prim, const Material& mat, TriangleMesh& mesh,
                      const std::string& where) const;
  Material material(int index);
  std::shared_ptr<const Texture> texture(int index, const Eigen::Vector3d& factor);
  std::shared_ptr<const Texture> image(int index);
  void read_channel(const tinygltf::Animation& anim, const tinygltf::AnimationChannel& channel,
                    Model& model);

  void warn(const std::string& what) const { mesh_import_detail::warn(warnings_, file_, what); }
  [[noreturn]] void fail(const std::string& cause) const { mesh_import_detail::fail(file_, cause); }

  const tinygltf::Model& doc_;
  const fs::path& file_;
  std::vector<std::string>* warnings_;
  const std::map<int, std::string>& image_failures_;
  std::vector<int> node_map_;  ///< glTF node -> Model::nodes index, -1 outside the scene
  std::map<int, std::vector<TriangleMesh>> meshes_;
  std::map<int, std::shared_ptr<const Texture>> images_;
  std::map<std::pair<int, std::array<double, 3>>, std::shared_ptr<const Texture>> textures_;
  bool cubic_warned_ = false;
};

void GltfReader::check_extensions() const {
  for (const std::string& ext : doc_.extensionsRequired) {
    if (unreadable_extension(ext)) fail("requires unsupported extension " + ext);
    // Quantized attributes are plain normalized or integer accessors, which are read anyway.
    if (ext != "KHR_mesh_quantization") warn("required extension " + ext + " ignored");
  }
}

std::vector<int> GltfReader::root_nodes() const {
  if (!doc_.scenes.empty()) {
    return item(doc_.scenes, std::max(doc_.defaultScene, 0), "scene").nodes;
  }
  // No scene at all: show every node that is nobody's child.
  warn("no scene defined; using every root node");
  std::vector<bool> is_child(doc_.nodes.size(), false);
  for (const tinygltf::Node& node : doc_.nodes) {
    for (int c : node.children) {
      if (c >= 0 && static_cast<std::size_t>(c) < is_child.size()) is_child[c] = true;
    }
  }
  std::vector<int> roots;
  for (std::size_t i = 0; i < is_child.size(); ++i) {
    if (!is_child[i]) roots.push_back(static_cast<int>(i));
  }
  return roots;
}

ModelNode GltfReader::node_transform(const tinygltf::Node& node, int index) const {
  auto check = [&](const std::vector<double>& v, std::size_t n, const char* key) {
    if (!v.empty() && v.size() != n) {
      fail("node " + std::to_string(index) + ": '" + key + "' is not an array of " +
           std::to_string(n) + " numbers");
    }
    return !v.empty();
  };
  ModelNode out;
  if (check(node.matrix, 16, "matrix")) {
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
  if (const auto& t = node.translation; check(t, 3, "translation")) {
    out.translation = {t[0], t[1], t[2]};
  }
  if (const auto& r = node.rotation; check(r, 4, "rotation")) {
    out.rotation = Eigen::Quaterniond(r[3], r[0], r[1], r[2]).normalized();  // glTF: x, y, z, w
  }
  if (const auto& s = node.scale; check(s, 3, "scale")) out.scale = {s[0], s[1], s[2]};
  return out;
}

void GltfReader::read_nodes(Model& model) {
  node_map_.assign(doc_.nodes.size(), -1);
  // Depth-first with an explicit stack (no recursion limit) stores parents before children.
  std::vector<std::pair<int, int>> stack;  // (glTF node, parent in Model::nodes)
  const std::vector<int> roots = root_nodes();
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, -1);
  while (!stack.empty()) {
    const auto [index, parent] = stack.back();
    stack.pop_back();
    const tinygltf::Node& node = item(doc_.nodes, index, "node");
    if (node_map_[index] >= 0) {
      fail("node " + std::to_string(index) + " is reached twice (cyclic or shared hierarchy)");
    }
    ModelNode out = node_transform(node, index);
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
  const GltfAccessor a = accessor(prim.indices);
  if (a.components != 1) fail(where + ": indices are not scalars");
  idx.reserve(a.values.size());
  for (double v : a.values) {
    const bool ok = v >= 0.0 && v < static_cast<double>(kBadIndex) && v == std::floor(v);
    idx.push_back(ok ? static_cast<std::uint32_t>(v) : kBadIndex);  // dropped later
  }
  return idx;
}

std::shared_ptr<const Texture> GltfReader::image(int index) {
  if (auto it = images_.find(index); it != images_.end()) return it->second;
  const tinygltf::Image& img = item(doc_.images, index, "image");
  std::string err;
  std::shared_ptr<const Texture> tex;
  if (const auto it = image_failures_.find(index); it != image_failures_.end()) {
    err = it->second;
  } else if (img.image.empty()) {
    err = "not loaded" + (img.uri.empty() ? std::string() : " from '" + img.uri + "'");
  } else {
    tex = texture_from_pixels(img.image.data(), img.image.size(), img.width, img.height,
                              img.component, img.bits, &err);
  }
  if (!tex) warn("image " + std::to_string(index) + ": " + err + "; using the base colour");
  return images_[index] = tex;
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

std::shared_ptr<const Texture> GltfReader::texture(int index, const Eigen::Vector3d& factor) {
  const int source = item(doc_.textures, index, "texture").source;
  if (source < 0) {  // e.g. only an extension's image (KTX2, WebP)
    warn("texture " + std::to_string(index) + " has no supported image; using the base colour");
    return nullptr;
  }
  const auto key =
      std::make_pair(source, std::array<double, 3>{factor.x(), factor.y(), factor.z()});
  if (auto it = textures_.find(key); it != textures_.end()) return it->second;
  std::shared_ptr<const Texture> tex = image(source);
  if (tex && factor != Eigen::Vector3d::Ones()) tex = tinted(*tex, factor);
  return textures_[key] = tex;
}

GltfReader::Material GltfReader::material(int index) {
  Material out;
  if (index < 0) return out;
  const tinygltf::PbrMetallicRoughness& pbr =
      item(doc_.materials, index, "material").pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() >= 3) {
    out.factor = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]};
  }
  if (pbr.baseColorTexture.index >= 0) {
    out.texture = texture(pbr.baseColorTexture.index, out.factor);
    out.tex_coord = std::max(0, pbr.baseColorTexture.texCoord);
  }
  return out;
}

void GltfReader::add_attributes(const tinygltf::Primitive& prim, const Material& mat,
                                TriangleMesh& mesh, const std::string& where) const {
  const std::size_t n = mesh.vertices.size();
  const auto uv = prim.attributes.find("TEXCOORD_" + std::to_string(mat.tex_coord));
  if (uv != prim.attributes.end()) {
    const GltfAccessor t = accessor(uv->second);
    if (t.components == 2 && t.count() == n) {
      for (std::size_t i = 0; i < n; ++i) {
        mesh.uvs.emplace_back(static_cast<float>(t.values[2 * i]),
                              static_cast<float>(t.values[2 * i + 1]));
      }
      mesh.texture = mat.texture;
    } else {
      warn(where + ": texture coordinates do not match the vertices; ignored");
    }
  }
  const auto colour = prim.attributes.find("COLOR_0");
  if (colour != prim.attributes.end()) {
    const GltfAccessor c = accessor(colour->second);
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
}

std::optional<TriangleMesh> GltfReader::primitive(const tinygltf::Primitive& prim,
                                                  const std::string& where) {
  const int mode = prim.mode;
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    warn(where + ": primitive mode " + std::to_string(mode) + " (points or lines) skipped");
    return std::nullopt;
  }
  const auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end()) {
    warn(where + ": no POSITION attribute; skipped");
    return std::nullopt;
  }
  const GltfAccessor p = accessor(position->second);
  if (p.components != 3) fail(where + ": POSITION is not a vec3");
  TriangleMesh mesh;
  const std::size_t n = p.count();
  for (std::size_t i = 0; i < n; ++i) {
    mesh.vertices.emplace_back(static_cast<float>(p.values[3 * i]),
                               static_cast<float>(p.values[3 * i + 1]),
                               static_cast<float>(p.values[3 * i + 2]));
  }
  const std::vector<std::uint32_t> idx = triangle_indices(prim, n, where);
  // Strip and fan orders as the glTF specification lists them.
  const bool triangles = mode == TINYGLTF_MODE_TRIANGLES;
  for (std::size_t i = 0; i + 2 < idx.size(); i += (triangles ? 3 : 1)) {
    if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
      mesh.triangles.push_back({idx[i + 1], idx[i + 2], idx[0]});
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP && i % 2 == 1) {
      mesh.triangles.push_back({idx[i], idx[i + 2], idx[i + 1]});
    } else {
      mesh.triangles.push_back({idx[i], idx[i + 1], idx[i + 2]});
    }
  }
  const Material mat = material(prim.material);
  mesh.base_color = linear_rgb8(mat.factor);
  add_attributes(prim, mat, mesh, where);
  if (!prim.targets.empty()) warn(where + ": morph targets ignored");
  return mesh;
}

const std::vector<TriangleMesh>& GltfReader::mesh(int index) {
  if (auto it = meshes_.find(index); it != meshes_.end()) return it->second;
  const tinygltf::Mesh& m = item(doc_.meshes, index, "mesh");
  // tinygltf drops primitives it cannot parse (and a 'primitives' that is no array) silently.
  if (m.primitives.empty()) warn("mesh " + std::to_string(index) + " has no usable primitives");
  std::vector<TriangleMesh> out;
  for (std::size_t p = 0; p < m.primitives.size(); ++p) {
    const std::string where = "mesh " + std::to_string(index) + " primitive " + std::to_string(p);
    if (auto part = primitive(m.primitives[p], where)) out.push_back(std::move(*part));
  }
  return meshes_[index] = std::move(out);
}

void GltfReader::read_parts(Model& model) {
  bool skinned = false;
  for (std::size_t g = 0; g < node_map_.size(); ++g) {
    if (node_map_[g] < 0) continue;
    const tinygltf::Node& node = doc_.nodes[g];
    skinned |= node.skin >= 0;
    if (node.mesh < 0) continue;
    for (const TriangleMesh& m : mesh(node.mesh)) {
      ModelPart part;
      part.mesh = m;
      part.node = node_map_[g];
      model.parts.push_back(std::move(part));
    }
  }
  if (skinned) warn("skins ignored; skinned meshes stay in their bind pose");
}

void GltfReader::read_channel(const tinygltf::Animation& anim, const tinygltf::AnimationChannel& ch,
                              Model& model) {
  const std::string where = "animation '" + anim.name + "'";
  const int node = ch.target_node;
  if (node < 0 || static_cast<std::size_t>(node) >= node_map_.size() || node_map_[node] < 0) {
    return;  // a node outside the shown scene
  }
  const std::string& path = ch.target_path;
  if (path == "weights") {
    warn(where + ": morph weight channel ignored");
    return;
  }
  if (path != "translation" && path != "rotation" && path != "scale") {
    warn(where + ": unknown channel path '" + path + "' ignored");
    return;
  }
  const tinygltf::AnimationSampler& s = item(anim.samplers, ch.sampler, "animation sampler");
  const GltfAccessor in = accessor(s.input);
  const GltfAccessor values = accessor(s.output);
  const bool cubic = s.interpolation == "CUBICSPLINE";
  if (cubic && !cubic_warned_) {
    warn(where + ": CUBICSPLINE keys interpolated linearly");
    cubic_warned_ = true;
  }
  const int width = path == "rotation" ? 4 : 3;
  if (in.components != 1 || values.components != width) {
    warn(where + ": channel with unexpected accessor types ignored");
    return;
  }
  // Cubic-spline outputs hold (in-tangent, value, out-tangent) per key; keep the value.
  const std::size_t stride = cubic ? 3 : 1;
  const std::size_t keys = std::min(in.count(), values.count() / stride);
  if (keys != in.count() || keys * stride != values.count()) {
    warn(where + ": key times and values differ in number; extra keys ignored");
  }
  const std::vector<double> times(in.values.begin(), in.values.begin() + keys);
  if (keys == 0 || !std::is_sorted(times.begin(), times.end())) {
    warn(where + ": channel without increasing key times ignored");
    return;
  }
  NodeAnimation& a = model.nodes[node_map_[node]].animation;
  std::vector<double>& dst_times = path == "translation" ? a.translation_times
                                   : path == "rotation"  ? a.rotation_times
                                                         : a.scale_times;
  if (!dst_times.empty()) {
    warn(where + ": node already has a " + path + " channel; keeping the first");
    return;
  }
  dst_times = times;
  const auto interp = s.interpolation == "STEP" ? NodeAnimation::Interpolation::kStep
                                                : NodeAnimation::Interpolation::kLinear;
  for (std::size_t k = 0; k < keys; ++k) {
    const double* v = &values.values[(k * stride + (cubic ? 1 : 0)) * width];
    if (path == "rotation") {
      a.rotations.push_back(Eigen::Quaterniond(v[3], v[0], v[1], v[2]).normalized());
    } else {
      (path == "translation" ? a.translations : a.scales).emplace_back(v[0], v[1], v[2]);
    }
  }
  (path == "translation" ? a.translation_interp
   : path == "rotation"  ? a.rotation_interp
                         : a.scale_interp) = interp;
}

Model GltfReader::read() {
  check_extensions();
  Model model;
  model.source = file_.string();
  model.root = y_up_to_z_up();
  read_nodes(model);
  read_parts(model);
  for (const tinygltf::Animation& anim : doc_.animations) {
    for (const tinygltf::AnimationChannel& ch : anim.channels) read_channel(anim, ch, model);
  }
  return model;
}

// ---------------------------------------------------------------------------------------------
// Files tinygltf should not be given, or whose failure it does not explain

std::uint32_t le32(const unsigned char* b) {
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

/// The GLB header: magic, version, total length.
std::optional<std::array<std::uint32_t, 3>> glb_header(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char b[12];
  if (!in.read(reinterpret_cast<char*>(b), sizeof(b))) return std::nullopt;
  return std::array<std::uint32_t, 3>{le32(b), le32(b + 4), le32(b + 8)};
}

/// The JSON of a .gltf, or of a .glb's first chunk when its header is intact; discarded (not
/// thrown) when it does not parse.
nlohmann::json sniff_json(const fs::path& file, bool binary) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  std::size_t begin = 0, end = bytes.size();
  if (binary) {
    if (bytes.size() < 20 || le32(&bytes[12]) > bytes.size() - 20) {
      return nlohmann::json::value_t::discarded;
    }
    begin = 20;
    end = 20 + le32(&bytes[12]);
  }
  return nlohmann::json::parse(bytes.begin() + begin, bytes.begin() + end, nullptr, false);
}

/// glTF 1.0 declares version "1.x" (or the number 1 in early files); tinygltf reads only 2.0.
bool is_gltf1_version(const nlohmann::json& doc) {
  if (!doc.is_object() || !doc.contains("asset") || !doc["asset"].is_object()) return false;
  const nlohmann::json& v = doc["asset"].value("version", nlohmann::json());
  if (v.is_number()) return v.get<double>() < 2.0;
  return v.is_string() && v.get<std::string>().rfind("1", 0) == 0;
}

/// assimp still reads glTF 1.0; like 2.0 it is y-up.
Model import_gltf1(const fs::path& file, std::vector<std::string>* warnings) {
  Model model = import_assimp(file, warnings);
  model.root = y_up_to_z_up();
  return model;
}

/// Passes tinygltf's non-fatal messages on, one warning a line.
void forward(const std::string& messages, const fs::path& file, std::vector<std::string>* out) {
  std::size_t at = 0;
  while (at < messages.size()) {
    const std::size_t nl = std::min(messages.find('\n', at), messages.size());
    if (nl > at) warn(out, file, messages.substr(at, nl - at));
    at = nl + 1;
  }
}

}  // namespace

Model import_gltf(const fs::path& file, std::vector<std::string>* warnings) {
  // Binary by magic, so a .gltf holding GLB bytes still loads and a .glb holding text fails
  // with a clear cause.
  const auto head = glb_header(file);
  const bool binary = head && (*head)[0] == 0x46546C67u;  // "glTF"
  if (!binary && lower(file.extension().string()) == ".glb") {
    fail(file, "not a binary glTF (bad magic)");
  }
  if (binary) {
    if ((*head)[1] == 1) return import_gltf1(file, warnings);
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    if (!ec && (*head)[2] > size) {
      fail(file, "truncated binary glTF: header declares " + std::to_string((*head)[2]) +
                     " bytes, file holds " + std::to_string(size));
    }
  }
  tinygltf::TinyGLTF loader;
  tinygltf::Model doc;
  ImageLoad images;
  images.doc = &doc;
  loader.SetImageLoader(&load_image, &images);
  std::string err, warn_text;
  const bool ok = binary ? loader.LoadBinaryFromFile(&doc, &err, &warn_text, file.string())
                         : loader.LoadASCIIFromFile(&doc, &err, &warn_text, file.string());
  if (!ok) {
    // tinygltf rejects glTF 1.0 and stumbles over compressed data without naming the reason.
    const nlohmann::json sniffed = sniff_json(file, binary);
    if (is_gltf1_version(sniffed)) return import_gltf1(file, warnings);
    if (sniffed.is_object() && sniffed.contains("extensionsRequired") &&
        sniffed["extensionsRequired"].is_array()) {
      for (const auto& e : sniffed["extensionsRequired"]) {
        if (e.is_string() && unreadable_extension(e.get<std::string>())) {
          fail(file, "requires unsupported extension " + e.get<std::string>());
        }
      }
    }
    fail(file, err.empty() ? "tinygltf could not read the file" : err);
  }
  if (doc.asset.version.rfind('1', 0) == 0) return import_gltf1(file, warnings);
  forward(warn_text, file, warnings);
  forward(err, file, warnings);
  return GltfReader(doc, file, warnings, images.failures).read();
}

}  // namespace kinsim::mesh_import_detail
