/// PLY meshes, read by kinsim itself rather than assimp: assimp's PLY reader loops for ever on a
/// header cut short, asserts on a face count larger than the faces present and reads past the
/// end of mutated files. Here the header is parsed within fixed limits, every element count is
/// checked against the bytes the file still holds before anything is allocated, and every value
/// and index is checked as it is read, so any input ends in a Model or one MeshError.

#include <array>
#include <charconv>
#include <cstring>
#include <fstream>
#include <optional>

#include "render/mesh/import_detail.hpp"
#include "render/mesh/texture_decode.hpp"

namespace kinsim::mesh_import_detail {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxHeaderBytes = 1 << 16;
constexpr std::size_t kMaxPolygonCorners = 1 << 10;
constexpr bool kBigEndianHost = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;

enum class Encoding { kAscii, kLittleEndian, kBigEndian };

enum class Scalar { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

std::optional<Scalar> scalar_type(const std::string& name) {
  static const std::pair<const char*, Scalar> kNames[] = {
      {"char", Scalar::kInt8},      {"int8", Scalar::kInt8},       {"uchar", Scalar::kUint8},
      {"uint8", Scalar::kUint8},    {"short", Scalar::kInt16},     {"int16", Scalar::kInt16},
      {"ushort", Scalar::kUint16},  {"uint16", Scalar::kUint16},   {"int", Scalar::kInt32},
      {"int32", Scalar::kInt32},    {"uint", Scalar::kUint32},     {"uint32", Scalar::kUint32},
      {"float", Scalar::kFloat32},  {"float32", Scalar::kFloat32}, {"double", Scalar::kFloat64},
      {"float64", Scalar::kFloat64}};
  for (const auto& [n, s] : kNames) {
    if (name == n) return s;
  }
  return std::nullopt;
}

std::size_t scalar_bytes(Scalar s) {
  switch (s) {
    case Scalar::kInt8:
    case Scalar::kUint8:
      return 1;
    case Scalar::kInt16:
    case Scalar::kUint16:
      return 2;
    case Scalar::kInt32:
    case Scalar::kUint32:
    case Scalar::kFloat32:
      return 4;
    case Scalar::kFloat64:
      return 8;
  }
  return 1;
}

bool is_float(Scalar s) {
  return s == Scalar::kFloat32 || s == Scalar::kFloat64;
}

struct Property {
  std::string name;
  Scalar type = Scalar::kFloat32;
  std::optional<Scalar> list_count;  ///< set for `property list COUNT TYPE NAME`
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;

  int find(std::initializer_list<const char*> names) const {
    for (const char* n : names) {
      for (std::size_t i = 0; i < properties.size(); ++i) {
        if (properties[i].name == n) return static_cast<int>(i);
      }
    }
    return -1;
  }

  /// The fewest bytes one row can take: lists may be empty, ASCII values take a digit and a
  /// separator each.
  std::size_t min_row_bytes(Encoding e) const {
    std::size_t bytes = 0;
    for (const Property& p : properties) {
      if (e == Encoding::kAscii) {
        bytes += 2;
      } else {
        bytes += scalar_bytes(p.list_count ? *p.list_count : p.type);
      }
    }
    return std::max<std::size_t>(bytes, 1);
  }
};

struct Header {
  Encoding encoding = Encoding::kAscii;
  std::vector<Element> elements;
  std::string texture_file;
  std::size_t body_offset = 0;  ///< first byte after end_header's line
  std::size_t body_line = 0;    ///< its line number, for ASCII messages
};

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

/// Reads the header line by line, within kMaxHeaderBytes.
Header parse_header(const std::string& data, const fs::path& file) {
  Header h;
  std::size_t pos = 0, line_no = 0;
  bool have_format = false;
  auto at = [&](const std::string& cause) {
    fail(file, "line " + std::to_string(line_no) + ": " + cause);
  };
  for (;;) {
    const std::size_t end = data.find('\n', pos);
    if (end == std::string::npos || end >= kMaxHeaderBytes) {
      fail(file, end == std::string::npos && data.size() < kMaxHeaderBytes
                     ? "file ends inside the PLY header (no end_header)"
                     : "no end_header within the first 64 KiB");
    }
    std::string line = data.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    const std::vector<std::string> w = words(line);
    if (line_no == 1) {
      if (w.size() != 1 || w[0] != "ply") fail(file, "not a PLY file (no 'ply' first line)");
      continue;
    }
    if (w.empty()) continue;
    const std::string& key = w[0];
    if (key == "end_header") break;
    if (key == "format") {
      if (w.size() != 3 || w[2] != "1.0") at("expected 'format ENCODING 1.0'");
      if (w[1] == "ascii") {
        h.encoding = Encoding::kAscii;
      } else if (w[1] == "binary_little_endian") {
        h.encoding = Encoding::kLittleEndian;
      } else if (w[1] == "binary_big_endian") {
        h.encoding = Encoding::kBigEndian;
      } else {
        at("unknown format '" + w[1] + "'");
      }
      have_format = true;
    } else if (key == "element") {
      if (w.size() != 3) at("expected 'element NAME COUNT'");
      Element e;
      e.name = w[1];
      const auto [ptr, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), e.count);
      if (ec != std::errc() || ptr != w[2].data() + w[2].size())
        at("bad element count '" + w[2] + "'");
      h.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (h.elements.empty()) at("property before any element");
      Property p;
      if (w.size() == 5 && w[1] == "list") {
        p.list_count = scalar_type(w[2]);
        const auto item = scalar_type(w[3]);
        if (!p.list_count || !item || is_float(*p.list_count)) at("bad list property types");
        p.type = *item;
        p.name = w[4];
      } else if (w.size() == 3) {
        const auto t = scalar_type(w[1]);
        if (!t) at("unknown property type '" + w[1] + "'");
        p.type = *t;
        p.name = w[2];
      } else {
        at("expected 'property TYPE NAME' or 'property list COUNT TYPE NAME'");
      }
      h.elements.back().properties.push_back(std::move(p));
    } else if (key == "comment" && w.size() >= 3 && w[1] == "TextureFile") {
      h.texture_file = w[2];
    }
    // comment, obj_info and the free text some exporters leave in the header are skipped.
  }
  if (!have_format) fail(file, "PLY header has no format line");
  h.body_offset = pos;
  h.body_line = line_no + 1;
  return h;
}

/// Reads one element's values in order, whatever the encoding. Every read is bounded by the
/// data's end; running past it is an error naming the element.
class BodyReader {
 public:
  BodyReader(const std::string& data, const Header& h, const fs::path& file)
      : data_(data), pos_(h.body_offset), line_(h.body_line), encoding_(h.encoding), file_(file) {}

  std::size_t remaining() const { return data_.size() - pos_; }

  double scalar(Scalar type, const char* what) {
    return encoding_ == Encoding::kAscii ? ascii(what) : binary(type, what);
  }

  /// Moves to the next line: ASCII rows are one per line, whatever their values.
  void end_row() {
    if (encoding_ != Encoding::kAscii) return;
    while (pos_ < data_.size() && data_[pos_] != '\n') {
      if (!std::isspace(static_cast<unsigned char>(data_[pos_]))) {
        fail(file_, "line " + std::to_string(line_) + ": more values than the header declares");
      }
      ++pos_;
    }
    if (pos_ < data_.size()) ++pos_;
    ++line_;
  }

 private:
  double ascii(const char* what) {
    while (pos_ < data_.size() && data_[pos_] != '\n' &&
           std::isspace(static_cast<unsigned char>(data_[pos_]))) {
      ++pos_;
    }
    const char* begin = data_.data() + pos_;
    const char* end = data_.data() + data_.size();
    const char* stop = begin;
    while (stop < end && !std::isspace(static_cast<unsigned char>(*stop))) ++stop;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(begin, stop, v);
    if (stop == begin || ec != std::errc() || ptr != stop) {
      fail(file_,
           "line " + std::to_string(line_) + ": " +
               (stop == begin
                    ? std::string("missing ") + what
                    : "bad " + std::string(what) + " '" +
                          std::string(begin, std::min<std::size_t>(stop - begin, 32)) + "'"));
    }
    pos_ += static_cast<std::size_t>(stop - begin);
    return v;
  }

  double binary(Scalar type, const char* what) {
    const std::size_t n = scalar_bytes(type);
    if (remaining() < n) fail(file_, std::string("file ends inside the ") + what + "s");
    std::array<unsigned char, 8> b{};
    std::memcpy(b.data(), data_.data() + pos_, n);
    pos_ += n;
    const bool swap = (encoding_ == Encoding::kBigEndian) != kBigEndianHost;
    if (swap) std::reverse(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(n));
    switch (type) {
      case Scalar::kInt8:
        return static_cast<std::int8_t>(b[0]);
      case Scalar::kUint8:
        return b[0];
      case Scalar::kInt16:
        return load<std::int16_t>(b);
      case Scalar::kUint16:
        return load<std::uint16_t>(b);
      case Scalar::kInt32:
        return load<std::int32_t>(b);
      case Scalar::kUint32:
        return load<std::uint32_t>(b);
      case Scalar::kFloat32:
        return load<float>(b);
      case Scalar::kFloat64:
        return load<double>(b);
    }
    return 0.0;
  }

  template <typename T>
  static double load(const std::array<unsigned char, 8>& b) {
    T v;
    std::memcpy(&v, b.data(), sizeof v);
    return static_cast<double>(v);
  }

  const std::string& data_;
  std::size_t pos_;
  std::size_t line_;
  Encoding encoding_;
  const fs::path& file_;
};

/// Reads one row's properties into `values` (lists into `lists`, their items checked as counts).
void read_row(BodyReader& in, const Element& e, std::vector<double>& values,
              std::vector<std::vector<double>>& lists, const fs::path& file) {
  for (std::size_t p = 0; p < e.properties.size(); ++p) {
    const Property& prop = e.properties[p];
    if (!prop.list_count) {
      values[p] = in.scalar(prop.type, "value");
      continue;
    }
    const double n = in.scalar(*prop.list_count, "list count");
    if (!(n >= 0.0) || n > static_cast<double>(kMaxPolygonCorners)) {
      fail(file, "'" + e.name + "' list of " + std::to_string(static_cast<long long>(n)) +
                     " items (at most " + std::to_string(kMaxPolygonCorners) + ")");
    }
    lists[p].resize(static_cast<std::size_t>(n));
    for (double& item : lists[p]) item = in.scalar(prop.type, "list item");
  }
  in.end_row();
}

Rgb8 colour(const std::vector<double>& v, const Element& e, const std::array<int, 3>& rgb) {
  Rgb8 out{};
  for (int c = 0; c < 3; ++c) {
    const Property& p = e.properties[static_cast<std::size_t>(rgb[c])];
    const double x = v[static_cast<std::size_t>(rgb[c])];
    out[c] =
        is_float(p.type) ? unit_to_byte(x) : static_cast<std::uint8_t>(std::clamp(x, 0.0, 255.0));
  }
  return out;
}

void read_vertices(BodyReader& in, const Element& e, TriangleMesh& mesh, const fs::path& file) {
  const int x = e.find({"x"}), y = e.find({"y"}), z = e.find({"z"});
  if (x < 0 || y < 0 || z < 0) fail(file, "vertex element without x, y and z");
  const std::array<int, 3> rgb{e.find({"red", "diffuse_red", "r"}),
                               e.find({"green", "diffuse_green", "g"}),
                               e.find({"blue", "diffuse_blue", "b"})};
  const bool has_colour = rgb[0] >= 0 && rgb[1] >= 0 && rgb[2] >= 0;
  const int u = e.find({"s", "u", "texture_u", "texture_s"});
  const int v = e.find({"t", "v", "texture_v", "texture_t"});
  std::vector<double> values(e.properties.size());
  std::vector<std::vector<double>> lists(e.properties.size());
  mesh.vertices.reserve(e.count);
  for (std::uint64_t i = 0; i < e.count; ++i) {
    read_row(in, e, values, lists, file);
    mesh.vertices.emplace_back(values[x], values[y], values[z]);
    if (has_colour) mesh.colors.push_back(colour(values, e, rgb));
    // PLY's texture origin is bottom-left, Texture's top-left.
    if (u >= 0 && v >= 0) mesh.uvs.emplace_back(values[u], 1.0 - values[v]);
  }
}

void read_faces(BodyReader& in, const Element& e, TriangleMesh& mesh, const fs::path& file) {
  const int corners = e.find({"vertex_indices", "vertex_index"});
  if (corners < 0 || !e.properties[static_cast<std::size_t>(corners)].list_count) {
    fail(file, "face element without a vertex_indices list");
  }
  std::vector<double> values(e.properties.size());
  std::vector<std::vector<double>> lists(e.properties.size());
  const double vertex_count = static_cast<double>(mesh.vertices.size());
  for (std::uint64_t f = 0; f < e.count; ++f) {
    read_row(in, e, values, lists, file);
    const std::vector<double>& idx = lists[static_cast<std::size_t>(corners)];
    for (double i : idx) {
      if (!(i >= 0.0 && i < vertex_count) || i != std::floor(i)) {
        fail(file, "face " + std::to_string(f) + ": vertex index " +
                       std::to_string(static_cast<long long>(i)) + " out of range (" +
                       std::to_string(mesh.vertices.size()) + " vertices)");
      }
    }
    // Polygons as fans, as the formats' convex faces allow.
    for (std::size_t k = 2; k < idx.size(); ++k) {
      mesh.triangles.push_back({static_cast<std::uint32_t>(idx[0]),
                                static_cast<std::uint32_t>(idx[k - 1]),
                                static_cast<std::uint32_t>(idx[k])});
    }
  }
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (!in || ec) fail(file, "cannot be opened for reading");
  std::string data(static_cast<std::size_t>(size), '\0');
  in.read(data.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) fail(file, "read error");
  return data;
}

}  // namespace

Model import_ply(const fs::path& file, std::vector<std::string>* warnings) {
  const std::string data = read_file(file);
  const Header header = parse_header(data, file);
  // Declared rows must fit in what is left of the file before any memory is set aside.
  double least_bytes = 0.0;
  for (const Element& e : header.elements) {
    least_bytes +=
        static_cast<double>(e.count) * static_cast<double>(e.min_row_bytes(header.encoding));
  }
  if (least_bytes > static_cast<double>(data.size() - header.body_offset)) {
    std::string counts;
    for (const Element& e : header.elements) {
      counts += (counts.empty() ? "" : ", ") + std::to_string(e.count) + " '" + e.name + "'";
    }
    fail(file, "header declares " + counts + " rows, more than the file's " +
                   std::to_string(data.size()) + " bytes can hold");
  }
  BodyReader in(data, header, file);
  TriangleMesh mesh;
  bool have_vertices = false;
  for (const Element& e : header.elements) {
    if (e.name == "vertex" && !have_vertices) {
      read_vertices(in, e, mesh, file);
      have_vertices = true;
    } else if (e.name == "face" && have_vertices) {
      read_faces(in, e, mesh, file);
    } else {
      // Other elements (edges, materials, a face list before its vertices) are read past.
      std::vector<double> values(e.properties.size());
      std::vector<std::vector<double>> lists(e.properties.size());
      for (std::uint64_t i = 0; i < e.count; ++i) read_row(in, e, values, lists, file);
    }
  }
  if (!header.texture_file.empty() && !mesh.uvs.empty()) {
    std::string err;
    mesh.texture = load_texture(file.parent_path() / header.texture_file, &err);
    if (!mesh.texture) {
      warn(warnings, file, "texture '" + header.texture_file + "': " + err + "; using the colour");
    }
  }
  Model model;
  model.source = file.string();
  model.parts.push_back({std::move(mesh), -1, 0.0});
  return model;
}

}  // namespace kinsim::mesh_import_detail
