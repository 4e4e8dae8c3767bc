#include "harness/pcd_reader.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace kinsim::cli {

namespace {

struct Field {
  std::string name;
  int size = 4, count = 1;
  char type = 'F';
};

/// LZF decompression (Marc Lehmann's liblzf format, which PCL's binary_compressed uses): a
/// control byte below 32 starts a literal run of ctrl + 1 bytes; otherwise it is a back
/// reference of (ctrl >> 5) + 2 bytes (7 means "plus the next byte") at an offset of
/// ((ctrl & 31) << 8) + next byte + 1.
bool lzf_decompress(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t m) {
  std::size_t i = 0, o = 0;
  while (i < n) {
    unsigned ctrl = in[i++];
    if (ctrl < 32) {
      const std::size_t len = ctrl + 1;
      if (i + len > n || o + len > m) return false;
      std::memcpy(out + o, in + i, len);
      i += len, o += len;
    } else {
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (i >= n) return false;
        len += in[i++];
      }
      if (i >= n) return false;
      const std::size_t back = ((std::size_t(ctrl) & 31) << 8) + in[i++] + 1;
      len += 2;
      if (back > o || o + len > m) return false;
      for (std::size_t k = 0; k < len; ++k, ++o) out[o] = out[o - back];  // may overlap
    }
  }
  return o == m;
}

float as_float(const std::uint8_t* p, const Field& f) {
  if (f.type == 'F' && f.size == 4) {
    float v;
    std::memcpy(&v, p, 4);
    return v;
  }
  if (f.type == 'F' && f.size == 8) {
    double v;
    std::memcpy(&v, p, 8);
    return float(v);
  }
  throw std::runtime_error("x, y and z must be float fields");
}

}  // namespace

PcdXyz read_pcd_xyz(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  auto fail = [&](const std::string& why) -> void {
    throw std::runtime_error(file.string() + ": " + why);
  };
  std::vector<Field> fields;
  std::size_t points = 0;
  PcdXyz cloud;
  std::string data, line;
  while (data.empty() && std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string key;
    s >> key;
    if (key == "FIELDS") {
      for (std::string name; s >> name;) fields.push_back({name});
    } else if (key == "SIZE") {
      for (Field& f : fields) s >> f.size;
    } else if (key == "TYPE") {
      for (Field& f : fields) s >> f.type;
    } else if (key == "COUNT") {
      for (Field& f : fields) s >> f.count;
    } else if (key == "WIDTH") {
      s >> cloud.width;
    } else if (key == "HEIGHT") {
      s >> cloud.height;
    } else if (key == "POINTS") {
      s >> points;
    } else if (key == "DATA") {
      s >> data;
    }
  }
  if (data.empty()) fail("no DATA line");
  if (points == 0) points = std::size_t(cloud.width) * std::size_t(cloud.height);
  if (points != std::size_t(cloud.width) * std::size_t(cloud.height))
    fail("POINTS != WIDTH * HEIGHT");
  int ix = -1, iy = -1, iz = -1;
  std::size_t point_bytes = 0;
  std::vector<std::size_t> offset(fields.size());
  for (std::size_t k = 0; k < fields.size(); ++k) {
    offset[k] = point_bytes;
    point_bytes += std::size_t(fields[k].size) * std::size_t(fields[k].count);
    if (fields[k].name == "x") ix = int(k);
    if (fields[k].name == "y") iy = int(k);
    if (fields[k].name == "z") iz = int(k);
  }
  if (ix < 0 || iy < 0 || iz < 0) fail("needs fields x, y and z");
  cloud.x.resize(points), cloud.y.resize(points), cloud.z.resize(points);
  const int xyz[3] = {ix, iy, iz};
  std::vector<float>* out[3] = {&cloud.x, &cloud.y, &cloud.z};

  if (data == "ascii") {
    std::vector<std::size_t> column(fields.size());  // first value of each field on a line
    std::size_t c = 0;
    for (std::size_t k = 0; k < fields.size(); ++k)
      column[k] = c, c += std::size_t(fields[k].count);
    for (std::size_t p = 0; p < points; ++p) {
      if (!std::getline(in, line)) fail("fewer points than POINTS");
      std::istringstream s(line);
      std::vector<std::string> values;
      for (std::string v; s >> v;) values.push_back(v);
      if (values.size() < c) fail("short line in DATA ascii");
      for (int a = 0; a < 3; ++a) (*out[a])[p] = std::stof(values[column[std::size_t(xyz[a])]]);
    }
    return cloud;
  }
  std::vector<std::uint8_t> bytes(points * point_bytes);
  if (data == "binary") {
    if (!in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size())))
      fail("truncated binary data");
    for (std::size_t p = 0; p < points; ++p)
      for (int a = 0; a < 3; ++a)
        (*out[a])[p] = as_float(&bytes[p * point_bytes + offset[std::size_t(xyz[a])]],
                                fields[std::size_t(xyz[a])]);
    return cloud;
  }
  if (data != "binary_compressed") fail("unknown DATA '" + data + "'");
  std::uint32_t sizes[2];
  if (!in.read(reinterpret_cast<char*>(sizes), sizeof sizes)) fail("truncated compressed header");
  if (sizes[1] != bytes.size()) fail("uncompressed size does not match the fields");
  std::vector<std::uint8_t> packed(sizes[0]);
  if (!in.read(reinterpret_cast<char*>(packed.data()), std::streamsize(packed.size())))
    fail("truncated compressed data");
  if (!lzf_decompress(packed.data(), packed.size(), bytes.data(), bytes.size()))
    fail("corrupt LZF data");
  // binary_compressed stores each field for all points in turn.
  std::size_t field_start = 0;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const std::size_t stride = std::size_t(fields[k].size) * std::size_t(fields[k].count);
    for (int a = 0; a < 3; ++a)
      if (xyz[a] == int(k))
        for (std::size_t p = 0; p < points; ++p)
          (*out[a])[p] = as_float(&bytes[field_start + p * stride], fields[k]);
    field_start += stride * points;
  }
  return cloud;
}

}  // namespace kinsim::cli
