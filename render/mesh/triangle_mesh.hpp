#pragma once
/// The one mesh type every importer and generator produces and the caster consumes.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace kinsim {

using Rgb8 = std::array<std::uint8_t, 3>;

/// An 8-bit RGB image, row-major, row 0 at the top (as PNG and JPEG store it).
struct Texture {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3

  /// Bilinear lookup at texture coordinates (u, v) with v = 0 at the top row; wraps (glTF and
  /// OBJ default to REPEAT).
  Rgb8 sample_bilinear(float u, float v) const;
};

/// Triangles with optional per-vertex texture coordinates and colours. Units are metres once
/// the mesh has been imported (importers apply the unit and axis conversions).
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Eigen::Vector2f> uvs;  ///< empty or one per vertex
  std::vector<Rgb8> colors;          ///< empty or one per vertex
  std::shared_ptr<const Texture> texture;  ///< sampled with uvs when both are present
  Rgb8 base_color{180, 180, 180};          ///< material colour when nothing else applies

  bool empty() const { return triangles.empty(); }

  /// Removes triangles with non-finite vertices, out-of-range indices or zero area; returns
  /// how many were removed so importers can warn.
  std::size_t drop_degenerate();

  /// Colour of the surface at barycentric (b1, b2) of triangle `tri` (vertex weights
  /// 1 - b1 - b2, b1, b2 as Embree reports them): texture, else vertex colours, else base.
  Rgb8 color_at(std::uint32_t tri, float b1, float b2) const;

  /// Surface area of all triangles (m^2).
  double area() const;
};

}  // namespace kinsim
