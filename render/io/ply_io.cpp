#include "render/io/ply_io.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "common/atomic_file.hpp"

namespace kinsim {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "binary_little_endian PLY is written straight from host memory");

void write_points_ply(const std::filesystem::path& file, const PointSet& points) {
  const std::size_t n = points.size();
  const bool has_normals = !points.normals.empty();
  const bool has_rgb = !points.colors.empty();
  if ((has_rgb && points.colors.size() != n) || (has_normals && points.normals.size() != n))
    throw std::runtime_error(file.string() + ": colours or normals do not match the points");

  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(n) +
                      "\nproperty float x\nproperty float y\nproperty float z\n";
  if (has_normals) bytes += "property float nx\nproperty float ny\nproperty float nz\n";
  if (has_rgb) bytes += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  bytes += "end_header\n";

  const std::size_t record = 12 + (has_normals ? 12 : 0) + (has_rgb ? 3 : 0);
  const std::size_t data_start = bytes.size();
  bytes.resize(data_start + n * record);
  char* out = bytes.data() + data_start;
  for (std::size_t i = 0; i < n; ++i) {
    std::memcpy(out, points.points[i].data(), 12);
    out += 12;
    if (has_normals) {
      std::memcpy(out, points.normals[i].data(), 12);
      out += 12;
    }
    if (has_rgb) {
      std::memcpy(out, points.colors[i].data(), 3);
      out += 3;
    }
  }
  write_file_atomic(file, bytes);
}

}  // namespace kinsim
