#pragma once
/// Helpers shared by the importers behind import_model (mesh_import.cpp, gltf_import.cpp,
/// assimp_import.cpp). Not installed: nothing outside render/mesh includes it.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "common/numbers.hpp"
#include "render/mesh/model.hpp"

namespace kinsim::mesh_import_detail {

/// Library messages span lines; MeshError and warnings promise one line each.
std::string one_line(const std::string& text);

/// Throws MeshError("<file>: <cause>").
[[noreturn]] void fail(const std::filesystem::path& file, const std::string& cause);

/// Appends "<file>: <what>" when the caller asked for warnings.
void warn(std::vector<std::string>* warnings, const std::filesystem::path& file,
          const std::string& what);

std::string lower(std::string s);

/// glTF's y-up frame to the world's z-up one: +90 deg about x takes (x, y, z) to (x, -z, y).
inline Eigen::Affine3d y_up_to_z_up() {
  return Eigen::Affine3d(Eigen::AngleAxisd(kPi / 2.0, Eigen::Vector3d::UnitX()));
}

inline std::uint8_t unit_to_byte(double x) {
  if (!std::isfinite(x)) x = 0.0;
  return static_cast<std::uint8_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0));
}

/// glTF factors and vertex colours are linear; Rgb8 and textures hold sRGB-encoded values.
inline double linear_to_srgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

inline double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

inline Rgb8 linear_rgb8(const Eigen::Vector3d& c) {
  return {unit_to_byte(linear_to_srgb(c.x())), unit_to_byte(linear_to_srgb(c.y())),
          unit_to_byte(linear_to_srgb(c.z()))};
}

/// glTF 2.0 (.gltf/.glb) through tinygltf, hierarchy and animations kept. glTF 1.0 files are
/// handed to import_assimp.
Model import_gltf(const std::filesystem::path& file, std::vector<std::string>* warnings);

/// PLY (ASCII and binary) by kinsim's own bounded reader.
Model import_ply(const std::filesystem::path& file, std::vector<std::string>* warnings);

/// Every format assimp reads, hierarchy flattened into the parts.
Model import_assimp(const std::filesystem::path& file, std::vector<std::string>* warnings);

}  // namespace kinsim::mesh_import_detail
