#include "render/noise/lateral_resample_row.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include <Eigen/Core>

#include "common/simd.hpp"
#include "render/frame/frame.hpp"
#include "render/noise/noise_math.hpp"

namespace kinsim {

static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "points are packed xyz");

/// Everything is computed for every pixel and the results selected, with the arithmetic, and its
/// order, of the Eigen expressions it stands for (a dot product sums x0*y0 + (x1*y1 + x2*y2)), so
/// every clone gives the bits of the scalar expressions.
KINSIM_SIMD_CLONES
void lateral_resample_row(int v, int W, int H, float sigma, float inv_fx, float inv_fy, float cx,
                          float cy, const float* __restrict du, const float* __restrict dv,
                          const float* __restrict depth, const float* __restrict points,
                          const float* __restrict normals, float* __restrict out_depth,
                          float* __restrict out_points, float* __restrict out_normals) {
  const float nan = Frame::kInvalid;
  for (int u = 0; u < W; ++u) {
    const float su = float(u) + sigma * du[u], sv = float(v) + sigma * dv[u];
    const int qu = std::clamp(noise_math::round_int(su), 0, W - 1);
    const int qv = std::clamp(noise_math::round_int(sv), 0, H - 1);
    const int q = qv * W + qu;
    const float zq = depth[q];
    const float nx = normals[3 * q], ny = normals[3 * q + 1], nz = normals[3 * q + 2];
    const float px = points[3 * q], py = points[3 * q + 1], pz = points[3 * q + 2];
    const float rx = (su - cx) * inv_fx, ry = (sv - cy) * inv_fy;  // the ray (rx, ry, 1)
    const float denom = nx * rx + (ny * ry + nz);  // < 0 where the plane faces the ray
    const float hit = (nx * px + (ny * py + nz * pz)) / denom;
    // The plane is edge-on: keep the pixel's depth.
    const float z = (denom < -1e-6f) & (hit > 0) ? hit : zq;
    const bool ok = std::abs(zq) <= FLT_MAX;  // std::isfinite, as a comparison
    out_depth[u] = ok ? z : nan;
    out_points[3 * u] = ok ? rx * z : nan;
    out_points[3 * u + 1] = ok ? ry * z : nan;
    out_points[3 * u + 2] = ok ? z : nan;
    out_normals[3 * u] = ok ? nx : nan;
    out_normals[3 * u + 1] = ok ? ny : nan;
    out_normals[3 * u + 2] = ok ? nz : nan;
  }
}

}  // namespace kinsim
