#include "core/normals/run_moments.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/simd.hpp"
#include "core/search/sorted_neighbours.hpp"

/// The lane helpers below pass GCC vector types by value; they are always inlined, so no call
/// (and no ABI that could differ between the SIMD clones) is ever made.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace kinsim::core {

CoordinatePlanes::CoordinatePlanes(const OrganizedCloud& cloud)
    : width_(cloud.width),
      height_(cloud.height),
      stride_(std::size_t(kPad) +
              (std::size_t(cloud.width) + kRunLanes - 1) / kRunLanes * kRunLanes +
              std::size_t(kPad)) {
  const std::size_t plane = stride_ * std::size_t(height_);
  storage_ = std::make_unique<float[]>(3 * plane);
  float* x = storage_.get();
  float* y = x + plane;
  float* z = y + plane;
  std::fill(x, x + 3 * plane, std::numeric_limits<float>::quiet_NaN());
  for (int v = 0; v < height_; ++v)
    for (int u = 0; u < width_; ++u) {
      const std::size_t j = std::size_t(v) * stride_ + kPad + std::size_t(u);
      const Eigen::Vector3f& p = cloud.points[std::size_t(v) * width_ + u];
      x[j] = p.x(), y[j] = p.y(), z[j] = p.z();
    }
  x_ = x, y_ = y, z_ = z;
}

namespace {

/// Pixels added to every side of a window: the double rounding of the bound below and the
/// float rounding of r and q (the float distance test accepts points a few ulps beyond r).
constexpr double kWindowSlack = 1.0;

/// Half-extent (pixels) along one image axis of where the r-ball around q can project. For
/// p = q + d, |d| ≤ r: |p_x/p_z − q_x/q_z| = |q_z·d_x − q_x·d_z| / (p_z·q_z)
/// ≤ r·√(q_x² + q_z²) / ((q_z − r)·q_z) (Cauchy–Schwarz, p_z ≥ q_z − r). Negative when the
/// ball reaches the camera plane.
double half_extent(double focal, double lateral, double z, double r) {
  const double zr = z - r;
  if (!(zr > 0.0)) return -1.0;
  return std::abs(focal) * r * std::sqrt(lateral * lateral + z * z) / (z * zr);
}

}  // namespace

RunWindow run_window(const CoordinatePlanes& planes, const Intrinsics& k, double grid_error_px,
                     int v, int u0, float radius, unsigned& unbounded) {
  unbounded = 0;
  RunWindow w;
  w.row0 = planes.height(), w.row1 = -1;
  w.du0 = planes.width(), w.du1 = -planes.width();
  if (!std::isfinite(grid_error_px)) {
    unbounded = (1u << kRunLanes) - 1;
    return w;
  }
  /// The neighbour's pixel and the query's may each stray from their projections by the
  /// grid error; the window is placed around the query's projection, not its pixel.
  const double slack = grid_error_px + kWindowSlack;
  const double r = radius;
  const std::size_t row = std::size_t(v) * planes.stride() + CoordinatePlanes::kPad;
  for (int lane = 0; lane < kRunLanes && u0 + lane < planes.width(); ++lane) {
    const std::size_t j = row + std::size_t(u0 + lane);
    const double qx = planes.x()[j], qy = planes.y()[j], qz = planes.z()[j];
    if (!(std::isfinite(qx) && std::isfinite(qy) && std::isfinite(qz))) continue;
    const double hu = half_extent(k.fx, qx, qz, r), hv = half_extent(k.fy, qy, qz, r);
    if (hu < 0.0 || hv < 0.0 || !(hu < planes.width()) || !(hv < planes.height())) {
      unbounded |= 1u << lane;
      continue;
    }
    const double pu = k.fx * qx / qz + k.cx, pv = k.fy * qy / qz + k.cy;
    const int c0 = int(std::floor(pu - hu - slack)), c1 = int(std::ceil(pu + hu + slack));
    const int r0 = int(std::floor(pv - hv - slack)), r1 = int(std::ceil(pv + hv + slack));
    w.du0 = std::min(w.du0, c0 - (u0 + lane));
    w.du1 = std::max(w.du1, c1 - (u0 + lane));
    w.row0 = std::min(w.row0, r0);
    w.row1 = std::max(w.row1, r1);
  }
  /// Clipped to the frame's rows, and to offsets at which some lane still sees a column of the
  /// frame (lane k sees column u0 + k + du), which keeps every load inside the padding.
  w.row0 = std::max(w.row0, 0);
  w.row1 = std::min(w.row1, planes.height() - 1);
  w.du0 = std::max(w.du0, -u0 - (kRunLanes - 1));
  w.du1 = std::min(w.du1, planes.width() - 1 - u0);
  if (w.du1 < w.du0) w.row1 = w.row0 - 1;
  return w;
}

namespace {

/// kRunLanes floats (ints); GCC maps the types onto zmm, ymm pairs or xmm quadruples per clone,
/// and the lane arithmetic, hence the result, is the same in all of them.
using Lanes = float __attribute__((vector_size(kRunLanes * sizeof(float))));
using Counts = int __attribute__((vector_size(kRunLanes * sizeof(int))));

__attribute__((always_inline)) inline Lanes load(const float* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

KINSIM_SIMD_CLONES
void sweep(const CoordinatePlanes& g, int v, int u0, const RunWindow& w, float r2,
           RunMoments& out) {
  const std::size_t origin = std::size_t(CoordinatePlanes::kPad + u0);
  const std::size_t q = std::size_t(v) * g.stride() + origin;
  const Lanes qx = load(g.x() + q), qy = load(g.y() + q), qz = load(g.z() + q);
  Lanes sx{}, sy{}, sz{}, sxx{}, sxy{}, sxz{}, syy{}, syz{}, szz{};
  Counts n{};
  for (int row = w.row0; row <= w.row1; ++row) {
    const std::size_t base = std::size_t(row) * g.stride() + origin;
    const float* x = g.x() + base;
    const float* y = g.y() + base;
    const float* z = g.z() + base;
    for (int du = w.du0; du <= w.du1; ++du) {
      /// The distance as FLANN forms it ((dx² + dy²) + dz²), the strict test against r² (NaN
      /// fails it), then masked adds: lanes outside the ball keep their sums bit for bit.
      const Lanes dx = load(x + du) - qx, dy = load(y + du) - qy, dz = load(z + du) - qz;
      const Lanes d2 = dx * dx + dy * dy + dz * dz;
      const Counts inside = d2 < r2;
      n = inside ? n + 1 : n;
      sxx = inside ? sxx + dx * dx : sxx;
      sxy = inside ? sxy + dx * dy : sxy;
      sxz = inside ? sxz + dx * dz : sxz;
      syy = inside ? syy + dy * dy : syy;
      syz = inside ? syz + dy * dz : syz;
      szz = inside ? szz + dz * dz : szz;
      sx = inside ? sx + dx : sx;
      sy = inside ? sy + dy : sy;
      sz = inside ? sz + dz : sz;
    }
  }
  const Lanes* order[9] = {&sxx, &sxy, &sxz, &syy, &syz, &szz, &sx, &sy, &sz};
  for (int k = 0; k < 9; ++k) std::memcpy(out.sums[k], order[k], sizeof(Lanes));
  std::memcpy(out.count, &n, sizeof n);
}

}  // namespace

void run_moments(const CoordinatePlanes& planes, int v, int u0, const RunWindow& window,
                 float radius, RunMoments& out) {
  sweep(planes, v, u0, window, detail::squared_radius(radius), out);
}

}  // namespace kinsim::core
