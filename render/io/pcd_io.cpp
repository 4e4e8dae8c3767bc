#include "render/io/pcd_io.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/pcd_header.hpp"
#include "render/io/pcl_rgba.hpp"

namespace kinsim {

namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "PCD binary data is written in host order, which PCL assumes is little-endian");

/// Header in PCL's exact spelling (common/pcd_header.hpp) so files are byte-identical. PCL
/// keeps the viewpoint as float (sensor_origin_, sensor_orientation_).
std::string header(const std::vector<PcdField>& fields, std::size_t width, std::size_t height,
                   const Eigen::Isometry3d& viewpoint) {
  const Eigen::Vector3f t = viewpoint.translation().cast<float>();
  const Eigen::Quaternionf q = Eigen::Quaterniond(viewpoint.rotation()).cast<float>();
  const float view[7] = {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()};
  return pcd_binary_header(fields, width, height, width * height, view);
}

inline char* put(char* out, const void* value, std::size_t size) {
  std::memcpy(out, value, size);
  return out + size;
}

}  // namespace

std::string frame_pcd_bytes(const Frame& frame, const Eigen::Isometry3d& viewpoint) {
  std::string bytes;
  frame_pcd_bytes(frame, viewpoint, bytes);
  return bytes;
}

void frame_pcd_bytes(const Frame& frame, const Eigen::Isometry3d& viewpoint, std::string& bytes) {
  const std::size_t width = static_cast<std::size_t>(std::max(frame.width(), 0));
  const std::size_t height = static_cast<std::size_t>(std::max(frame.height(), 0));
  const std::size_t n = width * height;
  if (frame.points.size() != n || frame.rgb.size() != n || frame.instance_id.size() != n)
    throw std::runtime_error("frame arrays do not match its " + std::to_string(width) + "x" +
                             std::to_string(height) + " sensor");

  // PointXYZRGBL registers its colour as uint32 "rgba".
  const std::string head =
      header({{"x"}, {"y"}, {"z"}, {"rgba", 'U'}, {"label", 'U'}}, width, height, viewpoint);
  const std::size_t data_start = head.size();
  constexpr std::size_t kRecord = 20;
  // Every byte is overwritten below: a buffer of the right size is reused as it is.
  bytes.resize(data_start + n * kRecord);
  std::memcpy(bytes.data(), head.data(), head.size());
  char* out = bytes.data() + data_start;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t rgba = pack_rgba(frame.rgb[i]);
    const std::uint32_t label = frame.instance_id[i];
    out = put(out, frame.points[i].data(), 3 * sizeof(float));
    out = put(out, &rgba, 4);
    out = put(out, &label, 4);
  }
}

void write_frame_pcd(const std::filesystem::path& file, const Frame& frame,
                     const Eigen::Isometry3d& viewpoint) {
  std::string bytes;
  try {
    bytes = frame_pcd_bytes(frame, viewpoint);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  write_file_atomic(file, bytes);
}

std::string points_pcd_bytes(const PointSet& points) {
  const std::size_t n = points.size();
  const bool has_rgb = !points.colors.empty();
  const bool has_normals = !points.normals.empty();
  if ((has_rgb && points.colors.size() != n) || (has_normals && points.normals.size() != n))
    throw std::runtime_error("colours or normals do not match the points");

  // The layouts of PointXYZ, PointXYZRGB, PointNormal and PointXYZRGBNormal. Their colour is
  // float "rgb", which PCL nevertheless declares as TYPE U.
  std::vector<PcdField> fields = {{"x"}, {"y"}, {"z"}};
  if (has_rgb) fields.push_back({"rgb", 'U'});
  if (has_normals)
    for (const char* name : {"normal_x", "normal_y", "normal_z", "curvature"})
      fields.push_back({name});
  std::string bytes = header(fields, n, 1, Eigen::Isometry3d::Identity());
  const std::size_t record = 12 + (has_rgb ? 4 : 0) + (has_normals ? 16 : 0);
  const std::size_t data_start = bytes.size();
  bytes.resize(data_start + n * record);
  char* out = bytes.data() + data_start;
  const float curvature = 0.0f;  // unknown for sampled surfaces; PCL's default
  for (std::size_t i = 0; i < n; ++i) {
    out = put(out, points.points[i].data(), 3 * sizeof(float));
    if (has_rgb) {
      const std::uint32_t rgba = pack_rgba(points.colors[i]);
      out = put(out, &rgba, 4);
    }
    if (has_normals) {
      out = put(out, points.normals[i].data(), 3 * sizeof(float));
      out = put(out, &curvature, 4);
    }
  }
  return bytes;
}

void write_points_pcd(const std::filesystem::path& file, const PointSet& points) {
  std::string bytes;
  try {
    bytes = points_pcd_bytes(points);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  write_file_atomic(file, bytes);
}

}  // namespace kinsim
