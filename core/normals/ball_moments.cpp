#include "core/normals/ball_moments.hpp"

#include <cstring>
#include <limits>

#include "common/simd.hpp"
#include "core/search/sorted_neighbours.hpp"

namespace kinsim::core {

CoordinateGrid::CoordinateGrid(const OrganizedCloud& cloud)
    : width(cloud.width),
      height(cloud.height),
      stride((std::size_t(cloud.width) + kLanes + kLanes - 1) / kLanes * kLanes) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  x.assign(stride * height, nan);
  y.assign(stride * height, nan);
  z.assign(stride * height, nan);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3f& p = cloud.points[std::size_t(v) * width + u];
      const std::size_t j = std::size_t(v) * stride + u;
      x[j] = p.x(), y[j] = p.y(), z[j] = p.z();
    }
}

namespace {

/// kLanes floats; GCC maps the type onto zmm, ymm pairs or xmm quadruples per clone, and the
/// lane arithmetic, hence the result, is the same in all of them.
using Lanes = float __attribute__((vector_size(CoordinateGrid::kLanes * sizeof(float))));

/// Per lane: the distance as FLANN forms it ((dx² + dy²) + dz²), the strict test against r²
/// (NaN points fail it), and the masked sums. Masking d before the products keeps NaN out.
KINSIM_SIMD_CLONES
void scan_footprint(const float* xs, const float* ys, const float* zs, std::size_t stride, int row0,
                    const RowSpan* spans, int rows, float qx, float qy, float qz, float r2,
                    float* out) {
  const Lanes zero = Lanes{} * 0.0f;
  Lanes n = zero, sx = zero, sy = zero, sz = zero, sxx = zero, sxy = zero, sxz = zero, syy = zero,
        syz = zero, szz = zero;
  const Lanes one = zero + 1.0f;
  for (int j = 0; j < rows; ++j) {
    const std::size_t base = std::size_t(row0 + j) * stride;
    for (int c = spans[j].first; c <= spans[j].last; c += CoordinateGrid::kLanes) {
      Lanes px, py, pz;  /// unaligned loads
      std::memcpy(&px, xs + base + c, sizeof px);
      std::memcpy(&py, ys + base + c, sizeof py);
      std::memcpy(&pz, zs + base + c, sizeof pz);
      Lanes dx = px - qx, dy = py - qy, dz = pz - qz;
      const Lanes d2 = dx * dx + dy * dy + dz * dz;
      const auto inside = d2 < r2;
      dx = inside ? dx : zero;
      dy = inside ? dy : zero;
      dz = inside ? dz : zero;
      n += inside ? one : zero;
      sx += dx, sy += dy, sz += dz;
      sxx += dx * dx, sxy += dx * dy, sxz += dx * dz;
      syy += dy * dy, syz += dy * dz, szz += dz * dz;
    }
  }
  /// Lanes summed by halving, a fixed order.
  const Lanes* sums[10] = {&sxx, &sxy, &sxz, &syy, &syz, &szz, &sx, &sy, &sz, &n};
  for (int s = 0; s < 10; ++s) {
    float t[CoordinateGrid::kLanes];
    std::memcpy(t, sums[s], sizeof t);
    for (int w = CoordinateGrid::kLanes / 2; w >= 1; w /= 2)
      for (int i = 0; i < w; ++i) t[i] += t[i + w];
    out[s] = t[0];
  }
}

}  // namespace

BallMoments ball_moments(const CoordinateGrid& grid, const Eigen::Vector3f& q, float radius,
                         int row0, const std::vector<RowSpan>& spans) {
  float out[10];
  scan_footprint(grid.x.data(), grid.y.data(), grid.z.data(), grid.stride, row0, spans.data(),
                 int(spans.size()), q.x(), q.y(), q.z(), detail::squared_radius(radius), out);
  BallMoments m;
  std::memcpy(m.sums, out, sizeof m.sums);
  m.count = int(out[9]);
  return m;
}

}  // namespace kinsim::core
