#include "render/noise/window_links.hpp"

#include "common/simd.hpp"

namespace kinsim {

namespace {

inline Eigen::Vector3f at(const float* __restrict xyz, int u) {
  return Eigen::Vector3f(xyz[3 * u], xyz[3 * u + 1], xyz[3 * u + 2]);
}

/// Whether valid pixel a (hit pa, normal na, offset na . pa) and pixel c are joined; every
/// term is evaluated (& instead of &&), so the loops have no branch.
inline bool joined(const Eigen::Vector3f& pa, const Eigen::Vector3f& na, float offset_a,
                   const Eigen::Vector3f& pc, const Eigen::Vector3f& nc, float tolerance) {
  return (pc.z() > 0) & on_plane(na, offset_a, pc, tolerance) &
         on_plane(nc, nc.dot(pc), pa, tolerance);
}

}  // namespace

KINSIM_SIMD_CLONES
void window_links_row(int width, float tolerance, const float* __restrict points,
                      const float* __restrict normals, const float* __restrict points_below,
                      const float* __restrict normals_below, std::uint8_t* __restrict valid,
                      std::uint8_t* __restrict right, std::uint8_t* __restrict down) {
  for (int u = 0; u < width; ++u) valid[u] = points[3 * u + 2] > 0;
  for (int u = 0; u + 1 < width; ++u) {
    const Eigen::Vector3f pa = at(points, u), na = at(normals, u);
    right[u] =
        (pa.z() > 0) & joined(pa, na, na.dot(pa), at(points, u + 1), at(normals, u + 1), tolerance);
  }
  if (width > 0) right[width - 1] = 0;
  if (!points_below) {
    for (int u = 0; u < width; ++u) down[u] = 0;
    return;
  }
  for (int u = 0; u < width; ++u) {
    const Eigen::Vector3f pa = at(points, u), na = at(normals, u);
    down[u] = (pa.z() > 0) &
              joined(pa, na, na.dot(pa), at(points_below, u), at(normals_below, u), tolerance);
  }
}

}  // namespace kinsim
