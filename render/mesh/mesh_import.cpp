#include "render/mesh/mesh_import.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstdio>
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
#include <png.h>
#include <assimp/Importer.hpp>
#include <nlohmann/json.hpp>
#ifdef KINSIM_HAVE_JPEG
#include <jpeglib.h>
#endif

namespace kinsim {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Bytes = std::vector<unsigned char>;

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint32_t kBadIndex = std::numeric_limits<std::uint32_t>::max();

// ---------------------------------------------------------------------------------------------
// Errors, warnings, colours, files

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

std::optional<Bytes> read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// ---------------------------------------------------------------------------------------------
// Images

std::shared_ptr<Texture> decode_png(const Bytes& bytes, std::string* err) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) {
    *err = image.message;
    return nullptr;
  }
  // RGBA then dropping alpha keeps the stored colour; reading RGB would composite onto black.
  image.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, rgba.data(), 0, nullptr)) {
    *err = image.message;
    png_image_free(&image);
    return nullptr;
  }
  auto tex = std::make_shared<Texture>();
  tex->width = static_cast<int>(image.width);
  tex->height = static_cast<int>(image.height);
  tex->rgb.resize(rgba.size() / 4 * 3);
  for (std::size_t i = 0, n = rgba.size() / 4; i < n; ++i) {
    std::copy_n(&rgba[4 * i], 3, &tex->rgb[3 * i]);
  }
  return tex;
}

#ifdef KINSIM_HAVE_JPEG
/// libjpeg reports fatal errors through a callback that must not return.
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpeg_quiet(j_common_ptr) {}  // recoverable warnings: the texture is still usable

void jpeg_fail(j_common_ptr info) {
  auto* e = reinterpret_cast<JpegError*>(info->err);
  info->err->format_message(info, e->message);
  std::longjmp(e->jump, 1);
}

std::shared_ptr<Texture> decode_jpeg(const Bytes& bytes, std::string* err) {
  jpeg_decompress_struct info{};
  JpegError jerr{};
  info.err = jpeg_std_error(&jerr.mgr);
  jerr.mgr.error_exit = jpeg_fail;
  jerr.mgr.output_message = jpeg_quiet;
  auto tex = std::make_shared<Texture>();  // allocated before setjmp: nothing leaks on longjmp
  if (setjmp(jerr.jump)) {
    *err = jerr.message;
    jpeg_destroy_decompress(&info);
    return nullptr;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, bytes.data(), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&info, TRUE);
  info.out_color_space = JCS_RGB;
  jpeg_start_decompress(&info);
  tex->width = static_cast<int>(info.output_width);
  tex->height = static_cast<int>(info.output_height);
  tex->rgb.resize(static_cast<std::size_t>(tex->width) * tex->height * 3);
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = &tex->rgb[static_cast<std::size_t>(info.output_scanline) * tex->width * 3];
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return tex;
}
#endif

/// PNG always; JPEG when built with libjpeg (KINSIM_HAVE_JPEG). Anything else is reported.
std::shared_ptr<Texture> decode_image(const Bytes& bytes, std::string* err) {
  static const unsigned char kPng[] = {0x89, 'P', 'N', 'G'};
  if (bytes.size() >= 4 && std::equal(kPng, kPng + 4, bytes.begin())) return decode_png(bytes, err);
  if (bytes.size() >= 2 && bytes[0] == 0xFF && bytes[1] == 0xD8) {
#ifdef KINSIM_HAVE_JPEG
    return decode_jpeg(bytes, err);
#else
    *err = "JPEG decoding not built in";
    return nullptr;
#endif
  }
  *err = "unsupported image format (PNG or JPEG expected)";
  return nullptr;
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
// glTF 2.0 containers: .gltf JSON or .glb, buffers from data URIs, files or the GLB chunk

std::uint32_t le32(const Bytes& b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
         static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

std::optional<Bytes> base64_decode(const std::string& in, std::size_t from) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+' || c == '-') return 62;
    if (c == '/' || c == '_') return 63;
    return -1;
  };
  Bytes out;
  out.reserve((in.size() - from) / 4 * 3);
  unsigned acc = 0;
  int bits = 0;
  for (std::size_t i = from; i < in.size() && in[i] != '='; ++i) {
    const int v = value(in[i]);
    if (v < 0) return std::nullopt;
    acc = (acc << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((acc >> bits) & 0xFF));
    }
  }
  return out;
}

std::string percent_decode(const std::string& in) {
  std::string out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] == '%' && i + 2 < in.size() && std::isxdigit(static_cast<unsigned char>(in[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(in[i + 2]))) {
      out += static_cast<char>(std::stoi(in.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += in[i];
    }
  }
  return out;
}

/// A parsed glTF file: its JSON and, for .glb, the binary chunk.
struct GltfSource {
  json doc;
  std::optional<Bytes> bin;
};

json parse_json(const fs::path& file, const char* begin, const char* end) {
  try {
    return json::parse(begin, end);
  } catch (const json::exception& e) {
    fail(file, std::string("invalid JSON: ") + e.what());
  }
}

GltfSource parse_glb(const fs::path& file, const Bytes& b) {
  if (b.size() < 12) fail(file, "truncated binary glTF (no complete header)");
  if (le32(b, 0) != 0x46546C67u) fail(file, "not a binary glTF (bad magic)");
  if (le32(b, 4) == 1) return {json{{"asset", {{"version", "1.0"}}}}, std::nullopt};  // to assimp
  if (le32(b, 4) != 2)
    fail(file, "binary glTF version " + std::to_string(le32(b, 4)) + " unsupported");
  const std::size_t total = le32(b, 8);
  if (total > b.size()) {
    fail(file, "truncated binary glTF: header declares " + std::to_string(total) +
                   " bytes, file holds " + std::to_string(b.size()));
  }
  GltfSource out;
  std::size_t at = 12;
  bool have_json = false;
  while (at + 8 <= total) {
    const std::size_t length = le32(b, at);
    const std::uint32_t type = le32(b, at + 4);
    if (length > total - at - 8) fail(file, "truncated binary glTF chunk");
    const char* data = reinterpret_cast<const char*>(b.data() + at + 8);
    if (!have_json) {
      if (type != 0x4E4F534Au) fail(file, "binary glTF does not start with a JSON chunk");
      out.doc = parse_json(file, data, data + length);
      have_json = true;
    } else if (type == 0x004E4942u && !out.bin) {
      out.bin = Bytes(data, data + length);
    }
    at += 8 + length;
  }
  if (!have_json) fail(file, "binary glTF without a JSON chunk");
  return out;
}

GltfSource parse_gltf_file(const fs::path& file) {
  const std::optional<Bytes> bytes = read_bytes(file);
  if (!bytes) fail(file, "cannot be read");
  if (lower(file.extension().string()) == ".glb") return parse_glb(file, *bytes);
  const char* text = reinterpret_cast<const char*>(bytes->data());
  return {parse_json(file, text, text + bytes->size()), std::nullopt};
}

// ---------------------------------------------------------------------------------------------
// glTF 2.0 document to Model

/// One accessor read into doubles (normalized integers mapped to [0, 1] or [-1, 1]).
struct AccessorData {
  std::vector<double> values;
  int components = 0;
  std::size_t count() const { return components > 0 ? values.size() / components : 0; }
};

int component_size(int type) {
  switch (type) {
    case 5120:  // BYTE
    case 5121:  // UNSIGNED_BYTE
      return 1;
    case 5122:  // SHORT
    case 5123:  // UNSIGNED_SHORT
      return 2;
    case 5125:  // UNSIGNED_INT
    case 5126:  // FLOAT
      return 4;
    default:
      return 0;
  }
}

int type_components(const std::string& type) {
  static const std::map<std::string, int> kTypes = {
      {"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}, {"MAT2", 4}, {"MAT3", 9}, {"MAT4", 16}};
  const auto it = kTypes.find(type);
  return it == kTypes.end() ? 0 : it->second;
}

double read_component(const unsigned char* p, int type, bool normalized) {
  auto load = [p](auto v) {
    std::memcpy(&v, p, sizeof(v));
    return v;
  };
  switch (type) {
    case 5126:
      return load(float{});
    case 5120: {
      const double v = load(std::int8_t{});
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case 5121: {
      const double v = load(std::uint8_t{});
      return normalized ? v / 255.0 : v;
    }
    case 5122: {
      const double v = load(std::int16_t{});
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case 5123: {
      const double v = load(std::uint16_t{});
      return normalized ? v / 65535.0 : v;
    }
    case 5125: {
      const double v = load(std::uint32_t{});
      return normalized ? v / 4294967295.0 : v;
    }
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

/// Reads a glTF document into a Model, checking every index, type and byte range: a malformed
/// file ends in MeshError, never in an out-of-bounds read.
class GltfReader {
 public:
  GltfReader(GltfSource source, const fs::path& file, std::vector<std::string>* warnings)
      : doc_(std::move(source.doc)),
        bin_(std::move(source.bin)),
        file_(file),
        warnings_(warnings) {}

  Model read();

 private:
  struct Material {
    Eigen::Vector3d factor = Eigen::Vector3d::Ones();
    std::shared_ptr<const Texture> texture;
    int tex_coord = 0;
  };
  struct Span {
    const unsigned char* data;
    std::size_t size;
    std::size_t stride;
  };

  // JSON access with type checks.
  const json& item(const char* array, int index) const;
  static const json* member(const json& obj, const char* key);
  long integer(const json& obj, const char* key, long fallback) const;
  std::size_t size_value(const json& obj, const char* key, std::size_t fallback) const;
  std::string text(const json& obj, const char* key, const std::string& fallback) const;
  std::vector<double> numbers(const json& obj, const char* key, std::size_t n) const;

  void check_document() const;
  void load_buffers();
  std::optional<Bytes> load_uri(const std::string& uri, std::string* err) const;
  Span view(long index) const;
  void read_view(long view_index, std::size_t offset, std::size_t count, int components, int type,
                 bool normalized, double* out) const;
  AccessorData accessor(long index) const;

  std::vector<long> root_nodes() const;
  void read_nodes(Model& model);
  ModelNode node_transform(const json& node) const;
  void read_parts(Model& model);
  const std::vector<TriangleMesh>& mesh(long index);
  std::optional<TriangleMesh> primitive(const json& prim, const std::string& where);
  std::vector<std::uint32_t> triangle_indices(const json& prim, std::size_t n,
                                              const std::string& where) const;
  void add_attributes(const json& prim, const Material& mat, TriangleMesh& mesh,
                      const std::string& where) const;
  Material material(long index);
  std::shared_ptr<const Texture> texture(long index, const Eigen::Vector3d& factor);
  std::shared_ptr<const Texture> image(long index);
  void read_animations(Model& model);
  void read_channel(const json& anim, const json& channel, Model& model);

  void warn(const std::string& what) const { kinsim::warn(warnings_, file_, what); }
  [[noreturn]] void fail(const std::string& cause) const { kinsim::fail(file_, cause); }

  json doc_;
  std::optional<Bytes> bin_;
  const fs::path& file_;
  std::vector<std::string>* warnings_;
  std::vector<Bytes> buffers_;
  std::vector<int> node_map_;  ///< glTF node -> Model::nodes index, -1 outside the scene
  std::map<long, std::vector<TriangleMesh>> meshes_;
  std::map<long, std::shared_ptr<const Texture>> images_;
  std::map<std::pair<long, std::array<double, 3>>, std::shared_ptr<const Texture>> textures_;
  bool cubic_warned_ = false;
  bool skinned_ = false;
};

const json* GltfReader::member(const json& obj, const char* key) {
  if (!obj.is_object()) return nullptr;
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

const json& GltfReader::item(const char* array, int index) const {
  const json* a = member(doc_, array);
  if (!a || !a->is_array() || index < 0 || static_cast<std::size_t>(index) >= a->size()) {
    fail(std::string(array) + "[" + std::to_string(index) + "] does not exist");
  }
  const json& out = (*a)[static_cast<std::size_t>(index)];
  if (!out.is_object()) fail(std::string(array) + "[" + std::to_string(index) + "] is no object");
  return out;
}

long GltfReader::integer(const json& obj, const char* key, long fallback) const {
  const json* v = member(obj, key);
  if (!v) return fallback;
  if (!v->is_number_integer()) fail(std::string("'") + key + "' is not an integer");
  const auto x = v->get<std::int64_t>();
  if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max()) {
    fail(std::string("'") + key + "' is out of range");
  }
  return static_cast<long>(x);
}

std::size_t GltfReader::size_value(const json& obj, const char* key, std::size_t fallback) const {
  const json* v = member(obj, key);
  if (!v) return fallback;
  if (!v->is_number_unsigned()) fail(std::string("'") + key + "' is not a non-negative integer");
  return v->get<std::size_t>();
}

std::string GltfReader::text(const json& obj, const char* key, const std::string& fallback) const {
  const json* v = member(obj, key);
  if (!v) return fallback;
  if (!v->is_string()) fail(std::string("'") + key + "' is not a string");
  return v->get<std::string>();
}

std::vector<double> GltfReader::numbers(const json& obj, const char* key, std::size_t n) const {
  const json* v = member(obj, key);
  if (!v) return {};
  if (!v->is_array() || v->size() != n) {
    fail(std::string("'") + key + "' is not an array of " + std::to_string(n) + " numbers");
  }
  std::vector<double> out;
  for (const json& x : *v) {
    if (!x.is_number()) fail(std::string("'") + key + "' holds a non-number");
    out.push_back(x.get<double>());
  }
  return out;
}

void GltfReader::check_document() const {
  if (!doc_.is_object()) fail("glTF JSON is not an object");
  const json* asset = member(doc_, "asset");
  if (!asset) fail("no 'asset' (not a glTF file)");
  const std::string version = text(*asset, "version", "");
  if (version.empty() || version[0] != '2') {
    fail("glTF version '" + version + "' unsupported (2.0 expected)");
  }
  if (const json* req = member(doc_, "extensionsRequired"); req && req->is_array()) {
    for (const json& e : *req) {
      const std::string ext = e.is_string() ? e.get<std::string>() : "?";
      if (ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression" ||
          ext == "KHR_texture_basisu" || ext == "EXT_texture_webp") {
        fail("requires unsupported extension " + ext);
      }
      if (ext != "KHR_mesh_quantization") warn("required extension " + ext + " ignored");
    }
  }
}

std::optional<Bytes> GltfReader::load_uri(const std::string& uri, std::string* err) const {
  if (uri.rfind("data:", 0) == 0) {
    const std::size_t comma = uri.find(',');
    if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos) {
      *err = "data URI is not base64";
      return std::nullopt;
    }
    std::optional<Bytes> b = base64_decode(uri, comma + 1);
    if (!b) *err = "invalid base64 data";
    return b;
  }
  const fs::path path = file_.parent_path() / percent_decode(uri);
  std::error_code ec;
  std::optional<Bytes> b;
  if (fs::is_regular_file(path, ec)) b = read_bytes(path);
  if (!b) *err = "file not found: " + uri;
  return b;
}

void GltfReader::load_buffers() {
  const json* list = member(doc_, "buffers");
  if (!list) return;
  if (!list->is_array()) fail("'buffers' is not an array");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const json& b = item("buffers", static_cast<int>(i));
    const std::string what = "buffer " + std::to_string(i);
    const std::size_t length = size_value(b, "byteLength", 0);
    Bytes data;
    if (member(b, "uri")) {
      std::string err;
      std::optional<Bytes> loaded = load_uri(text(b, "uri", ""), &err);
      if (!loaded) fail(what + ": " + err);
      data = std::move(*loaded);
    } else if (i == 0 && bin_) {
      data = std::move(*bin_);  // the GLB binary chunk
      bin_.reset();
    } else {
      fail(what + " has no data");
    }
    if (data.size() < length) {
      fail(what + " holds " + std::to_string(data.size()) + " bytes, fewer than its byteLength " +
           std::to_string(length) + " (truncated?)");
    }
    buffers_.push_back(std::move(data));
  }
}

GltfReader::Span GltfReader::view(long index) const {
  const json& v = item("bufferViews", static_cast<int>(index));
  const long buffer = integer(v, "buffer", -1);
  if (buffer < 0 || static_cast<std::size_t>(buffer) >= buffers_.size()) {
    fail("bufferView " + std::to_string(index) + " names a missing buffer");
  }
  const Bytes& data = buffers_[static_cast<std::size_t>(buffer)];
  const std::size_t offset = size_value(v, "byteOffset", 0);
  const std::size_t length = size_value(v, "byteLength", 0);
  if (offset > data.size() || length > data.size() - offset) {
    fail("bufferView " + std::to_string(index) + " overruns its buffer");
  }
  return {data.data() + offset, length, size_value(v, "byteStride", 0)};
}

void GltfReader::read_view(long view_index, std::size_t offset, std::size_t count, int components,
                           int type, bool normalized, double* out) const {
  const int size = component_size(type);
  if (size == 0) fail("unsupported component type " + std::to_string(type));
  const Span s = view(view_index);
  const std::size_t element = static_cast<std::size_t>(size) * components;
  const std::size_t stride = s.stride ? s.stride : element;
  if (stride < element) fail("bufferView " + std::to_string(view_index) + " stride too small");
  if (count == 0) return;
  const bool fits = offset <= s.size && element <= s.size - offset &&
                    count - 1 <= (s.size - offset - element) / stride;
  if (!fits) fail("accessor data overruns bufferView " + std::to_string(view_index));
  const unsigned char* base = s.data + offset;
  for (std::size_t i = 0; i < count; ++i) {
    for (int c = 0; c < components; ++c) {
      out[i * components + c] = read_component(base + i * stride + c * size, type, normalized);
    }
  }
}

AccessorData GltfReader::accessor(long index) const {
  const json& a = item("accessors", static_cast<int>(index));
  const std::string name = "accessor " + std::to_string(index);
  AccessorData out;
  out.components = type_components(text(a, "type", ""));
  if (out.components == 0) fail(name + " has an unknown type");
  const int type = static_cast<int>(integer(a, "componentType", 0));
  const bool normalized = member(a, "normalized") && (*member(a, "normalized")) == true;
  const std::size_t count = size_value(a, "count", 0);
  // A hostile count must not allocate before the range check can reject it.
  if (count > (std::size_t{1} << 28)) fail(name + " is implausibly large");
  out.values.assign(count * out.components, 0.0);
  if (member(a, "bufferView")) {
    read_view(integer(a, "bufferView", -1), size_value(a, "byteOffset", 0), count, out.components,
              type, normalized, out.values.data());
  }
  const json* sparse = member(a, "sparse");
  if (!sparse) return out;
  const std::size_t n = size_value(*sparse, "count", 0);
  if (n > count) fail(name + " has more sparse values than elements");
  const json* idx = member(*sparse, "indices");
  const json* val = member(*sparse, "values");
  if (!idx || !val) fail(name + " has incomplete sparse data");
  std::vector<double> where(n);
  std::vector<double> values(n * out.components);
  read_view(integer(*idx, "bufferView", -1), size_value(*idx, "byteOffset", 0), n, 1,
            static_cast<int>(integer(*idx, "componentType", 0)), false, where.data());
  read_view(integer(*val, "bufferView", -1), size_value(*val, "byteOffset", 0), n, out.components,
            type, normalized, values.data());
  for (std::size_t i = 0; i < n; ++i) {
    if (!(where[i] >= 0.0 && where[i] < static_cast<double>(count))) {
      fail(name + " has a sparse index out of range");
    }
    std::copy_n(values.begin() + i * out.components, out.components,
                out.values.begin() + static_cast<std::size_t>(where[i]) * out.components);
  }
  return out;
}

std::vector<long> GltfReader::root_nodes() const {
  std::vector<long> roots;
  const json* scenes = member(doc_, "scenes");
  if (scenes && scenes->is_array() && !scenes->empty()) {
    const long scene = integer(doc_, "scene", 0);
    const json& s = item("scenes", static_cast<int>(scene));
    if (const json* nodes = member(s, "nodes")) {
      if (!nodes->is_array()) fail("scene 'nodes' is not an array");
      for (const json& n : *nodes) roots.push_back(n.is_number_integer() ? n.get<long>() : -1);
    }
    return roots;
  }
  // No scene at all: show every node that is nobody's child.
  warn("no scene defined; using every root node");
  const json* nodes = member(doc_, "nodes");
  const std::size_t count = nodes && nodes->is_array() ? nodes->size() : 0;
  std::vector<bool> is_child(count, false);
  for (std::size_t i = 0; i < count; ++i) {
    if (const json* ch = member((*nodes)[i], "children"); ch && ch->is_array()) {
      for (const json& c : *ch) {
        if (c.is_number_unsigned() && c.get<std::size_t>() < count)
          is_child[c.get<std::size_t>()] = true;
      }
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (!is_child[i]) roots.push_back(static_cast<long>(i));
  }
  return roots;
}

ModelNode GltfReader::node_transform(const json& node) const {
  ModelNode out;
  const std::vector<double> matrix = numbers(node, "matrix", 16);
  if (!matrix.empty()) {
    Eigen::Matrix4d m;
    for (int i = 0; i < 16; ++i) m(i % 4, i / 4) = matrix[i];  // column-major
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
  if (const auto t = numbers(node, "translation", 3); !t.empty())
    out.translation = {t[0], t[1], t[2]};
  if (const auto r = numbers(node, "rotation", 4); !r.empty()) {
    out.rotation = Eigen::Quaterniond(r[3], r[0], r[1], r[2]).normalized();  // glTF: x, y, z, w
  }
  if (const auto s = numbers(node, "scale", 3); !s.empty()) out.scale = {s[0], s[1], s[2]};
  return out;
}

void GltfReader::read_nodes(Model& model) {
  const json* nodes = member(doc_, "nodes");
  node_map_.assign(nodes && nodes->is_array() ? nodes->size() : 0, -1);
  // Depth-first with an explicit stack (no recursion limit) stores parents before children.
  std::vector<std::pair<long, int>> stack;  // (glTF node, parent in Model::nodes)
  const std::vector<long> roots = root_nodes();
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, -1);
  while (!stack.empty()) {
    const auto [index, parent] = stack.back();
    stack.pop_back();
    const json& node = item("nodes", static_cast<int>(index));
    if (node_map_[index] >= 0) {
      fail("node " + std::to_string(index) + " is reached twice (cyclic or shared hierarchy)");
    }
    ModelNode out = node_transform(node);
    out.parent = parent;
    node_map_[index] = static_cast<int>(model.nodes.size());
    model.nodes.push_back(out);
    const json* children = member(node, "children");
    if (!children) continue;
    if (!children->is_array()) fail("node " + std::to_string(index) + ": 'children' not an array");
    for (auto c = children->rbegin(); c != children->rend(); ++c) {
      stack.emplace_back(c->is_number_integer() ? c->get<long>() : -1, node_map_[index]);
    }
  }
}

std::vector<std::uint32_t> GltfReader::triangle_indices(const json& prim, std::size_t n,
                                                        const std::string& where) const {
  std::vector<std::uint32_t> idx;
  if (!member(prim, "indices")) {
    idx.resize(n);
    for (std::size_t i = 0; i < n; ++i) idx[i] = static_cast<std::uint32_t>(i);
    return idx;
  }
  const AccessorData a = accessor(integer(prim, "indices", -1));
  if (a.components != 1) fail(where + ": indices are not scalars");
  idx.reserve(a.values.size());
  for (double v : a.values) {
    const bool ok = v >= 0.0 && v < static_cast<double>(kBadIndex) && v == std::floor(v);
    idx.push_back(ok ? static_cast<std::uint32_t>(v) : kBadIndex);  // dropped later
  }
  return idx;
}

std::shared_ptr<const Texture> GltfReader::image(long index) {
  if (auto it = images_.find(index); it != images_.end()) return it->second;
  const json& img = item("images", static_cast<int>(index));
  const std::string what = "image " + std::to_string(index);
  std::optional<Bytes> bytes;
  std::string err;
  if (member(img, "uri")) {
    bytes = load_uri(text(img, "uri", ""), &err);
  } else {
    const Span v = view(integer(img, "bufferView", -1));
    bytes = Bytes(v.data, v.data + v.size);
  }
  // A missing or undecodable image costs the texture, not the geometry.
  std::shared_ptr<const Texture> tex = bytes ? decode_image(*bytes, &err) : nullptr;
  if (!tex) warn(what + ": " + err + "; using the base colour");
  return images_[index] = tex;
}

std::shared_ptr<const Texture> GltfReader::texture(long index, const Eigen::Vector3d& factor) {
  const long source = integer(item("textures", static_cast<int>(index)), "source", -1);
  if (source < 0) {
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

GltfReader::Material GltfReader::material(long index) {
  Material out;
  if (index < 0) return out;
  const json* pbr = member(item("materials", static_cast<int>(index)), "pbrMetallicRoughness");
  if (!pbr) return out;
  if (const auto f = numbers(*pbr, "baseColorFactor", 4); !f.empty())
    out.factor = {f[0], f[1], f[2]};
  if (const json* info = member(*pbr, "baseColorTexture")) {
    out.texture = texture(integer(*info, "index", -1), out.factor);
    out.tex_coord = static_cast<int>(std::max(0L, integer(*info, "texCoord", 0)));
  }
  return out;
}

void GltfReader::add_attributes(const json& prim, const Material& mat, TriangleMesh& mesh,
                                const std::string& where) const {
  const json& attributes = *member(prim, "attributes");
  const std::size_t n = mesh.vertices.size();
  const std::string uv_name = "TEXCOORD_" + std::to_string(mat.tex_coord);
  if (member(attributes, uv_name.c_str())) {
    const AccessorData t = accessor(integer(attributes, uv_name.c_str(), -1));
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
  if (member(attributes, "COLOR_0")) {
    const AccessorData c = accessor(integer(attributes, "COLOR_0", -1));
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

std::optional<TriangleMesh> GltfReader::primitive(const json& prim, const std::string& where) {
  constexpr long kTriangles = 4, kStrip = 5, kFan = 6;
  const long mode = integer(prim, "mode", kTriangles);
  if (mode != kTriangles && mode != kStrip && mode != kFan) {
    warn(where + ": primitive mode " + std::to_string(mode) + " (points or lines) skipped");
    return std::nullopt;
  }
  const json* attributes = member(prim, "attributes");
  if (!attributes || !member(*attributes, "POSITION")) {
    warn(where + ": no POSITION attribute; skipped");
    return std::nullopt;
  }
  const AccessorData p = accessor(integer(*attributes, "POSITION", -1));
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
  for (std::size_t i = 0; i + 2 < idx.size(); i += (mode == kTriangles ? 3 : 1)) {
    if (mode == kFan) {
      mesh.triangles.push_back({idx[i + 1], idx[i + 2], idx[0]});
    } else if (mode == kStrip && i % 2 == 1) {
      mesh.triangles.push_back({idx[i], idx[i + 2], idx[i + 1]});
    } else {
      mesh.triangles.push_back({idx[i], idx[i + 1], idx[i + 2]});
    }
  }
  const Material mat = material(integer(prim, "material", -1));
  mesh.base_color = linear_rgb8(mat.factor);
  add_attributes(prim, mat, mesh, where);
  if (member(prim, "targets")) warn(where + ": morph targets ignored");
  return mesh;
}

const std::vector<TriangleMesh>& GltfReader::mesh(long index) {
  if (auto it = meshes_.find(index); it != meshes_.end()) return it->second;
  const json* prims = member(item("meshes", static_cast<int>(index)), "primitives");
  if (!prims || !prims->is_array()) fail("mesh " + std::to_string(index) + " has no primitives");
  std::vector<TriangleMesh> out;
  for (std::size_t p = 0; p < prims->size(); ++p) {
    const std::string where = "mesh " + std::to_string(index) + " primitive " + std::to_string(p);
    if (auto mesh = primitive((*prims)[p], where)) out.push_back(std::move(*mesh));
  }
  return meshes_[index] = std::move(out);
}

void GltfReader::read_parts(Model& model) {
  for (std::size_t g = 0; g < node_map_.size(); ++g) {
    if (node_map_[g] < 0) continue;
    const json& node = item("nodes", static_cast<int>(g));
    if (member(node, "skin")) skinned_ = true;
    if (!member(node, "mesh")) continue;
    for (const TriangleMesh& m : mesh(integer(node, "mesh", -1))) {
      ModelPart part;
      part.mesh = m;
      part.node = node_map_[g];
      model.parts.push_back(std::move(part));
    }
  }
  if (skinned_) warn("skins ignored; skinned meshes stay in their bind pose");
}

void GltfReader::read_channel(const json& anim, const json& ch, Model& model) {
  const std::string where = "animation '" + text(anim, "name", "") + "'";
  const json* target = member(ch, "target");
  if (!target) fail(where + ": channel without target");
  const long node = integer(*target, "node", -1);
  if (node < 0 || static_cast<std::size_t>(node) >= node_map_.size() || node_map_[node] < 0) {
    return;  // a node outside the shown scene
  }
  const std::string path = text(*target, "path", "");
  if (path == "weights") {
    warn(where + ": morph weight channel ignored");
    return;
  }
  if (path != "translation" && path != "rotation" && path != "scale") {
    warn(where + ": unknown channel path '" + path + "' ignored");
    return;
  }
  const long sampler = integer(ch, "sampler", -1);
  const json* samplers = member(anim, "samplers");
  if (!samplers || !samplers->is_array() || sampler < 0 ||
      static_cast<std::size_t>(sampler) >= samplers->size()) {
    fail(where + ": channel names a missing sampler");
  }
  const json& s = (*samplers)[static_cast<std::size_t>(sampler)];
  const std::string interpolation = text(s, "interpolation", "LINEAR");
  const AccessorData in = accessor(integer(s, "input", -1));
  const AccessorData values = accessor(integer(s, "output", -1));
  const bool cubic = interpolation == "CUBICSPLINE";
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
  const auto interp = interpolation == "STEP" ? NodeAnimation::Interpolation::kStep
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

void GltfReader::read_animations(Model& model) {
  const json* anims = member(doc_, "animations");
  if (!anims || !anims->is_array()) return;
  for (const json& anim : *anims) {
    const json* channels = member(anim, "channels");
    if (!channels || !channels->is_array()) continue;
    for (const json& ch : *channels) read_channel(anim, ch, model);
  }
}

Model GltfReader::read() {
  check_document();
  load_buffers();
  Model model;
  model.source = file_.string();
  // glTF is y-up; +90 deg about x takes (x, y, z) to (x, -z, y), i.e. +y to +z.
  model.root = Eigen::AngleAxisd(kPi / 2.0, Eigen::Vector3d::UnitX());
  read_nodes(model);
  read_parts(model);
  read_animations(model);
  return model;
}

Model import_assimp(const fs::path& file, std::vector<std::string>* warnings);

/// glTF 1.0 (version "1.0" or the number 1) predates this reader; assimp still reads it.
bool is_gltf1(const json& doc) {
  const json* asset = doc.is_object() && doc.contains("asset") ? &doc["asset"] : nullptr;
  const json* version =
      asset && asset->is_object() && asset->contains("version") ? &(*asset)["version"] : nullptr;
  if (!version) return false;
  if (version->is_number()) return version->get<double>() < 2.0;
  return version->is_string() && version->get<std::string>().rfind("1.", 0) == 0;
}

Model import_gltf(const fs::path& file, std::vector<std::string>* warnings) {
  GltfSource source = parse_gltf_file(file);
  if (is_gltf1(source.doc)) {
    Model model = import_assimp(file, warnings);
    model.root = Eigen::AngleAxisd(kPi / 2.0, Eigen::Vector3d::UnitX());  // y-up like 2.0
    return model;
  }
  return GltfReader(std::move(source), file, warnings).read();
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
      const std::optional<Bytes> bytes = read_bytes(p);
      if (bytes) return decode_image(*bytes, err);
    }
    *err = "file not found";
    return nullptr;
  }

  static std::shared_ptr<const Texture> embedded(const aiTexture& t, std::string* err) {
    if (t.mHeight == 0) {  // compressed (PNG, JPEG ...) of mWidth bytes
      const auto* data = reinterpret_cast<const unsigned char*>(t.pcData);
      return decode_image(Bytes(data, data + t.mWidth), err);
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

/// Assimp's OFF reader reserves whatever the header's counts ask for, so a corrupt count costs
/// gigabytes before it fails. Each vertex line holds at least 6 bytes and each face line 8.
void check_off_counts(const fs::path& file) {
  std::ifstream in(file);
  std::string magic;
  double vertices = 0.0, faces = 0.0;
  in >> magic;
  if (magic.find("OFF") == std::string::npos || magic.find("BINARY") != std::string::npos) return;
  if (magic.size() > 3 && magic.compare(magic.size() - 3, 3, "OFF") != 0) return;
  if (!(in >> vertices >> faces)) return;  // let assimp report it
  std::error_code ec;
  const double size = static_cast<double>(fs::file_size(file, ec));
  if (!ec && 6.0 * vertices + 8.0 * faces > size) {
    fail(file, "header declares " + std::to_string(static_cast<long long>(vertices)) +
                   " vertices and " + std::to_string(static_cast<long long>(faces)) +
                   " faces, more than the file can hold");
  }
}

Model import_assimp(const fs::path& file, std::vector<std::string>* warnings) {
  if (lower(file.extension().string()) == ".off") check_off_counts(file);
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

// ---------------------------------------------------------------------------------------------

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
