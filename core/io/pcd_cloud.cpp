#include "core/io/pcd_cloud.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/huge_pages.hpp"
#include "common/pcd_header.hpp"
#include "core/search/organized_search.hpp"

namespace kinsim::core {

namespace {

struct Field {
  std::string name;
  int size = 4;
  char type = 'F';
  int count = 1;
  std::size_t offset = 0;  ///< bytes into a binary record
  std::size_t column = 0;  ///< first token of an ascii record
};

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw std::runtime_error(path + ": " + why);
}

std::uint32_t decode_bits(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

/// Where each field the core uses lives, or -1.
struct Layout {
  int x = -1, y = -1, z = -1, rgb = -1, nx = -1, ny = -1, nz = -1, curvature = -1, label = -1;
  bool normals() const { return nx >= 0 && ny >= 0 && nz >= 0; }
};

/// The header's fields and sizes, and where the data starts.
struct PcdHeader {
  std::vector<Field> fields;
  int width = 0, height = 0;
  long long points = -1;
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  std::string data;                    ///< ascii, binary or binary_compressed
  std::size_t body = 0;                ///< offset of the first data byte
  std::size_t record = 0, tokens = 0;  ///< bytes of a binary record, tokens of an ascii one
  Layout at;
};

/// A header count or size, strictly: "abc", "-1" or "1e9" in a count is a corrupt file.
long long header_integer(const std::string& path, const std::string& key, const std::string& v,
                         long long max) {
  long long out = 0;
  const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || ptr != v.data() + v.size() || out < 0 || out > max) {
    fail(path, key + " '" + v.substr(0, 32) + "' is not a count in 0.." + std::to_string(max));
  }
  return out;
}

/// The lines up to DATA, within the first 64 KiB; throws for a header without one, with
/// mismatched field lists or with counts no file could hold.
PcdHeader parse_header(const std::string& path, const std::string& bytes) {
  constexpr std::size_t kMaxHeaderBytes = 1 << 16;
  constexpr long long kMaxSide = 1 << 20;
  PcdHeader h;
  std::vector<Field>& fields = h.fields;
  std::size_t pos = 0;
  while (h.data.empty()) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos || eol > kMaxHeaderBytes) {
      fail(path, eol == std::string::npos && bytes.size() <= kMaxHeaderBytes
                     ? "header has no DATA line"
                     : "no DATA line within the first 64 KiB (not a PCD file?)");
    }
    std::istringstream line(bytes.substr(pos, eol - pos));
    pos = eol + 1;
    std::string key;
    if (!(line >> key) || key[0] == '#') continue;
    std::vector<std::string> values;
    for (std::string v; line >> v;) values.push_back(v);
    if (key == "FIELDS") {
      if (values.size() > 1024) fail(path, "more than 1024 FIELDS");
      fields.resize(values.size());
      for (std::size_t i = 0; i < values.size(); ++i) fields[i].name = values[i];
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      if (values.size() != fields.size()) fail(path, key + " does not match FIELDS");
      for (std::size_t i = 0; i < values.size(); ++i) {
        if (key == "SIZE") fields[i].size = int(header_integer(path, key, values[i], 8));
        if (key == "TYPE") fields[i].type = values[i][0];
        if (key == "COUNT") fields[i].count = int(header_integer(path, key, values[i], 1 << 16));
      }
    } else if (key == "WIDTH" && !values.empty()) {
      h.width = int(header_integer(path, key, values[0], kMaxSide));
    } else if (key == "HEIGHT" && !values.empty()) {
      h.height = int(header_integer(path, key, values[0], kMaxSide));
    } else if (key == "POINTS" && !values.empty()) {
      h.points = header_integer(path, key, values[0], kMaxSide * kMaxSide);
    } else if (key == "VIEWPOINT" && values.size() >= 3) {
      for (int k = 0; k < 3; ++k) h.viewpoint[k] = std::strtof(values[k].c_str(), nullptr);
      if (!h.viewpoint.allFinite()) fail(path, "VIEWPOINT is not finite");
    } else if (key == "DATA") {
      h.data = values.empty() ? std::string("?") : values[0];
    }
  }
  h.body = pos;
  if (h.height <= 0) h.height = 1;
  if (h.width <= 0 || h.points != (long long)h.width * h.height)
    fail(path, "WIDTH x HEIGHT does not match POINTS");
  return h;
}

/// Each field's place in a record, and which fields the core reads.
void lay_out(const std::string& path, PcdHeader& h) {
  Layout& at = h.at;
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    Field& f = h.fields[i];
    const bool sized = (f.type == 'F' && (f.size == 4 || f.size == 8)) ||
                       ((f.type == 'U' || f.type == 'I') &&
                        (f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8));
    if (!sized || f.count < 1)
      fail(path, "field " + f.name + " has an unsupported SIZE/TYPE/COUNT");
    f.offset = h.record;
    f.column = h.tokens;
    h.record += std::size_t(f.size) * f.count;
    h.tokens += f.count;
    const int id = int(i);
    if (f.name == "x") at.x = id;
    if (f.name == "y") at.y = id;
    if (f.name == "z") at.z = id;
    if ((f.name == "rgb" || f.name == "rgba") && f.size == 4) at.rgb = id;
    if (f.name == "normal_x") at.nx = id;
    if (f.name == "normal_y") at.ny = id;
    if (f.name == "normal_z") at.nz = id;
    if (f.name == "curvature") at.curvature = id;
    if (f.name == "label") at.label = id;
  }
  if (at.x < 0 || at.y < 0 || at.z < 0) fail(path, "fields x y z are required");
}

/// A label or packed-colour value as uint32; one no uint32 holds (NaN in a float field, a
/// negative integer) is 0, never the undefined conversion.
std::uint32_t uint32_or_zero(double v) {
  return v >= 0.0 && v <= 4294967295.0 ? std::uint32_t(v) : 0u;
}

/// Every encoding reduces to "element e of field f of point i" as a value or as bits.
template <class Value, class Bits>
void fill(PcdCloud& cloud, const Layout& at, std::size_t n, Value&& value, Bits&& bits) {
  const bool has_normals = at.normals();
  for (std::size_t i = 0; i < n; ++i) {
    cloud.points[i] =
        Eigen::Vector3f(float(value(i, at.x)), float(value(i, at.y)), float(value(i, at.z)));
    if (at.rgb >= 0) cloud.rgb[i] = bits(i, at.rgb);
    if (has_normals)
      cloud.normals[i] =
          Eigen::Vector3f(float(value(i, at.nx)), float(value(i, at.ny)), float(value(i, at.nz)));
    if (at.curvature >= 0) cloud.curvature[i] = float(value(i, at.curvature));
    if (at.label >= 0) cloud.labels[i] = uint32_or_zero(value(i, at.label));
  }
}

/// ASCII records: whitespace-separated tokens, parsed strictly ("abc" is an error naming its
/// line) and as strtod would round them.
void decode_ascii(const std::string& path, const std::string& bytes, const PcdHeader& h,
                  std::size_t n, PcdCloud& cloud) {
  const std::vector<Field>& fields = h.fields;
  // Each token takes a character and a separator: check before allocating n * tokens values.
  if (double(n) * double(h.tokens) * 2.0 > double(bytes.size() - h.body) + 1.0) {
    fail(path, "ascii data ends before POINTS points");
  }
  std::vector<double> value(n * h.tokens);
  const char* p = bytes.data() + h.body;
  const char* const end = bytes.data() + bytes.size();
  std::size_t line = 1 + std::size_t(std::count(bytes.data(), p, '\n'));
  for (std::size_t k = 0; k < value.size(); ++k) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) line += *p++ == '\n';
    if (p == end) fail(path, "ascii data ends before POINTS points");
    const char* stop = p;
    while (stop < end && !std::isspace(static_cast<unsigned char>(*stop))) ++stop;
    const char* first = *p == '+' ? p + 1 : p;
    const auto [ptr, ec] = std::from_chars(first, stop, value[k]);
    if (ptr != stop || ec != std::errc()) {
      fail(path, "line " + std::to_string(line) + ": bad value '" +
                     std::string(p, std::size_t(std::min<std::ptrdiff_t>(stop - p, 32))) + "'");
    }
    p = stop;
  }
  auto number = [&](std::size_t i, int f) { return value[i * h.tokens + fields[f].column]; };
  fill(cloud, h.at, n, number, [&](std::size_t i, int f) {
    // PCL writes rgb as the float with the packed bits, rgba as an unsigned integer.
    const double v = number(i, f);
    if (fields[f].type == 'F') {
      const float packed = float(v);
      std::uint32_t b;
      std::memcpy(&b, &packed, 4);
      return b;
    }
    return uint32_or_zero(v);
  });
}

/// Element 0 of one field of every point, as fill() converts it (through double), to
/// store(i, value): the field of point i starts at base + i * stride. One loop per SIZE/TYPE, so
/// the common float fields decode at memory speed.
template <class Store>
void each_value(const char* base, std::size_t stride, const Field& f, std::size_t n,
                Store&& store) {
  auto loop = [&](auto type) {
    using T = decltype(type);
    for (std::size_t i = 0; i < n; ++i) {
      T v;
      std::memcpy(&v, base + i * stride, sizeof(T));
      store(i, double(v));
    }
  };
  if (f.type == 'F') return f.size == 4 ? loop(float()) : loop(double());
  if (f.type == 'U') {
    if (f.size == 1) return loop(std::uint8_t());
    if (f.size == 2) return loop(std::uint16_t());
    if (f.size == 4) return loop(std::uint32_t());
    return loop(std::uint64_t());
  }
  if (f.size == 1) return loop(std::int8_t());
  if (f.size == 2) return loop(std::int16_t());
  if (f.size == 4) return loop(std::int32_t());
  return loop(std::int64_t());
}

/// The fields fill() reads, field by field: field f of point i starts at start(f) + i * step(f).
/// Gives what fill() gives with decode() and decode_bits().
template <class Start, class Step>
void fill_fields(PcdCloud& cloud, const PcdHeader& h, std::size_t n, Start&& start, Step&& step) {
  const Layout& at = h.at;
  auto column = [&](int f, auto&& store) { each_value(start(f), step(f), h.fields[f], n, store); };
  const int xyz[3] = {at.x, at.y, at.z};
  for (int k = 0; k < 3; ++k)
    column(xyz[k], [&](std::size_t i, double v) { cloud.points[i][k] = float(v); });
  if (at.rgb >= 0) {
    const char* p = start(at.rgb);
    const std::size_t s = step(at.rgb);
    for (std::size_t i = 0; i < n; ++i) cloud.rgb[i] = decode_bits(p + i * s);
  }
  if (at.normals()) {
    const int nxyz[3] = {at.nx, at.ny, at.nz};
    for (int k = 0; k < 3; ++k)
      column(nxyz[k], [&](std::size_t i, double v) { cloud.normals[i][k] = float(v); });
  }
  if (at.curvature >= 0)
    column(at.curvature, [&](std::size_t i, double v) { cloud.curvature[i] = float(v); });
  if (at.label >= 0)
    column(at.label, [&](std::size_t i, double v) { cloud.labels[i] = uint32_or_zero(v); });
}

void decode_binary(const std::string& path, const std::string& bytes, const PcdHeader& h,
                   std::size_t n, PcdCloud& cloud) {
  const std::vector<Field>& fields = h.fields;
  const std::size_t record = h.record;
  if (double(bytes.size() - h.body) < double(n) * double(record)) {
    fail(path, "binary data ends before POINTS points");
  }
  const char* base = bytes.data() + h.body;
  fill_fields(
      cloud, h, n, [&](int f) { return base + fields[f].offset; }, [&](int) { return record; });
}

void decode_binary_compressed(const std::string& path, const std::string& bytes, const PcdHeader& h,
                              std::size_t n, PcdCloud& cloud) {
  const std::vector<Field>& fields = h.fields;
  const std::size_t pos = h.body;
  if (bytes.size() - pos < 8) fail(path, "binary_compressed data has no size header");
  const std::uint32_t packed = decode_bits(bytes.data() + pos);
  const std::uint32_t unpacked = decode_bits(bytes.data() + pos + 4);
  if (bytes.size() - pos - 8 < packed) fail(path, "binary_compressed data is truncated");
  if (double(unpacked) != double(n) * double(h.record)) {
    fail(path, "binary_compressed size does not match the fields");
  }
  // Every byte is written by the decompression (or it throws): no clearing first.
  const std::unique_ptr<char[]> plain(new char[unpacked]);
  prepare_pages(plain.get(), unpacked);
  try {
    lzf_decompress(bytes.data() + pos + 8, packed, plain.get(), unpacked);
  } catch (const std::exception& e) {
    fail(path, e.what());
  }
  /// Field-major: all points' values of the first field, then of the second, ...
  fill_fields(
      cloud, h, n, [&](int f) { return plain.get() + fields[f].offset * n; },
      [&](int f) { return std::size_t(fields[f].size) * fields[f].count; });
}

/// The fewest bytes POINTS records can take in each encoding; checked before anything is
/// allocated. LZF expands at most about 88 times (a 3-byte reference copies 264 bytes).
void check_body_size(const std::string& path, const std::string& bytes, const PcdHeader& h) {
  const double n = double(h.points), body = double(bytes.size() - h.body);
  const double least = h.data == "ascii"               ? n * double(h.tokens) * 2.0 - 1.0
                       : h.data == "binary_compressed" ? n * double(h.record) / 88.0
                                                       : n * double(h.record);
  if (least > body) {
    fail(path, "header declares " + std::to_string(h.points) + " points, more than the file's " +
                   std::to_string(bytes.size()) + " bytes can hold");
  }
}

/// The whole file, refusing what is not a regular file (a FIFO or device would never end).
std::string read_bytes(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) fail(path, "file not found");
  if (fs::is_directory(st)) fail(path, "is a directory, not a PCD file");
  if (!fs::is_regular_file(st)) fail(path, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!in || ec) fail(path, "cannot open file");
  std::string bytes;
  bytes.reserve(std::size_t(size));
  prepare_pages(bytes.data(), std::size_t(size));
  bytes.resize(std::size_t(size));
  in.read(bytes.data(), std::streamsize(size));
  if (std::uintmax_t(in.gcount()) != size) fail(path, "read error");
  return bytes;
}

}  // namespace

PcdCloud read_pcd(const std::string& path) {
  const std::string bytes = read_bytes(path);
  PcdHeader h = parse_header(path, bytes);
  lay_out(path, h);
  check_body_size(path, bytes, h);
  PcdCloud cloud;
  cloud.width = h.width;
  cloud.height = h.height;
  cloud.viewpoint = h.viewpoint;
  const std::size_t n = std::size_t(h.points);
  cloud.points = huge_page_vector<Eigen::Vector3f>(n);
  if (h.at.rgb >= 0) cloud.rgb = huge_page_vector<std::uint32_t>(n);
  if (h.at.normals()) cloud.normals = huge_page_vector<Eigen::Vector3f>(n);
  if (h.at.curvature >= 0) cloud.curvature = huge_page_vector<float>(n);
  if (h.at.label >= 0) cloud.labels = huge_page_vector<std::uint32_t>(n);

  if (h.data == "ascii")
    decode_ascii(path, bytes, h, n, cloud);
  else if (h.data == "binary")
    decode_binary(path, bytes, h, n, cloud);
  else if (h.data == "binary_compressed")
    decode_binary_compressed(path, bytes, h, n, cloud);
  else
    fail(path, "unknown DATA encoding '" + h.data + "'");
  return cloud;
}

OrganizedCloud to_organized_cloud(const PcdCloud& pcd) {
  OrganizedCloud cloud;
  cloud.width = pcd.width;
  cloud.height = pcd.height;
  cloud.points = pcd.points;
  cloud.viewpoint = pcd.viewpoint;
  if (!cloud.organized()) throw std::runtime_error("cloud is not organized (height 1)");
  cloud.intrinsics = estimate_intrinsics(cloud).intrinsics;
  return cloud;
}

void append_pcd_compressed_body(std::string& out, const char* field_major, std::size_t size,
                                int threads) {
  if (size > 0xffffffffu) throw std::runtime_error("too much data for binary_compressed");
  const std::size_t sizes_at = out.size();
  out.append(8, '\0');
  lzf_compress(field_major, size, out, threads);
  const std::size_t packed = out.size() - sizes_at - 8;
  if (packed > 0xffffffffu) throw std::runtime_error("too much data for binary_compressed");
  const std::uint32_t sizes[2] = {std::uint32_t(packed), std::uint32_t(size)};
  std::memcpy(out.data() + sizes_at, sizes, 8);
}

void write_point_normal_pcd(const std::string& path, int width, int height,
                            const std::vector<Eigen::Vector3f>& points, const NormalCloud& normals,
                            const Eigen::Vector3f& viewpoint, PcdEncoding encoding, int threads) {
  const float view[7] = {viewpoint.x(), viewpoint.y(), viewpoint.z(), 1, 0, 0, 0};
  const bool compressed = encoding == PcdEncoding::kBinaryCompressed;
  const std::size_t n = points.size();
  std::string out = pcd_binary_header(
      {{"x"}, {"y"}, {"z"}, {"normal_x"}, {"normal_y"}, {"normal_z"}, {"curvature"}},
      std::size_t(width), std::size_t(height), n, view, compressed);
  // One allocation of the file's size, on huge pages (see common/huge_pages.hpp).
  const std::size_t most = out.size() + 8 + n * 28 + n * 28 / 32 + 64;
  out.reserve(most);
  prepare_pages(out.data(), most);
  if (compressed) {
    // Field by field: x of every point, then y, ...; every element is written below.
    std::unique_ptr<float[]> fields(new float[n * 7]);
    prepare_pages(fields.get(), n * 28);
    float* p = fields.get();
    for (int k = 0; k < 3; ++k)
      for (std::size_t i = 0; i < n; ++i) p[k * n + i] = points[i][k];
    for (int k = 0; k < 3; ++k)
      for (std::size_t i = 0; i < n; ++i) p[(3 + k) * n + i] = normals.normals[i][k];
    std::memcpy(p + 6 * n, normals.curvature.data(), n * sizeof(float));
    append_pcd_compressed_body(out, reinterpret_cast<const char*>(p), n * 28, threads);
  } else {
    const std::size_t start = out.size();
    out.resize(start + n * 28);
    char* p = out.data() + start;
    for (std::size_t i = 0; i < n; ++i, p += 28) {
      std::memcpy(p, points[i].data(), 12);
      std::memcpy(p + 12, normals.normals[i].data(), 12);
      std::memcpy(p + 24, &normals.curvature[i], 4);
    }
  }
  write_file_atomic(path, out);
}

}  // namespace kinsim::core
