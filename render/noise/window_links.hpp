#pragma once
/// The links of the correlation window test (Dropouts): which neighbouring pixels lie on one
/// surface, one image row at a time, as loops the compiler vectorizes (AVX-512 / AVX2 /
/// baseline clones, compiled with the options in render/CMakeLists.txt).

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace kinsim {

/// Whether hit p lies on the tangent plane {x : n . x = offset} of another pixel's hit: the
/// disparity between p and the plane along p's ray is fb * |n . p - offset| / (z_p * |offset|),
/// compared here without a division (`tolerance` = jump_px / fb). Exact for planes.
inline bool on_plane(const Eigen::Vector3f& n, float offset, const Eigen::Vector3f& p,
                     float tolerance) {
  return std::abs(n.dot(p) - offset) <= tolerance * std::abs(offset) * p.z();
}

/// For each pixel u of a row (packed xyz points and normals, `width` pixels): valid[u] = it has
/// a return (z > 0); right[u] = valid and joined to pixel u + 1; down[u] = valid and joined to
/// pixel u of the row below (`points_below`, `normals_below`; null for the last row: 0). Two
/// pixels are joined when each lies on the other's tangent plane (on_plane) and both are valid.
void window_links_row(int width, float tolerance, const float* points, const float* normals,
                      const float* points_below, const float* normals_below, std::uint8_t* valid,
                      std::uint8_t* right, std::uint8_t* down);

}  // namespace kinsim
