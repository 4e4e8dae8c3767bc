#include "core/normals/run_moments.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/huge_pages.hpp"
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
  /// Uninitialized (every entry is written below) and in huge pages where the kernel offers
  /// them: a VGA frame's planes span a thousand 4 KB pages, each a fault on first touch.
  storage_.reset(new float[3 * plane]);
  advise_huge_pages(storage_.get(), 3 * plane * sizeof(float));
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

/// Per lane, the bounds of where the r-ball around q can project. Half-extent along one image
/// axis: for p = q + d, |d| ≤ r: |p_x/p_z − q_x/q_z| = |q_z·d_x − q_x·d_z| / (p_z·q_z)
/// ≤ r·√(q_x² + q_z²) / ((q_z − r)·q_z) (Cauchy–Schwarz, p_z ≥ q_z − r); no finite bound when
/// the ball reaches the camera plane. Written on vector types so that the lanes vectorize.
struct LaneBounds {
  alignas(64) long long c0[kRunLanes], c1[kRunLanes], r0[kRunLanes], r1[kRunLanes];
  alignas(64) long long state[kRunLanes];  ///< 0: invalid query, 1: bounded, 2: unbounded
};

/// Eight lanes of double, and the matching integers.
using D8 = double __attribute__((vector_size(8 * sizeof(double))));
using L8 = long long __attribute__((vector_size(8 * sizeof(long long))));
using F8 = float __attribute__((vector_size(8 * sizeof(float))));

__attribute__((always_inline)) inline D8 sqrt8(D8 v) {
  double t[8];
  std::memcpy(t, &v, sizeof t);
  for (double& x : t) x = std::sqrt(x);
  std::memcpy(&v, t, sizeof v);
  return v;
}
/// floor and ceil of values well inside the integer range (NaN lanes give garbage, masked).
__attribute__((always_inline)) inline L8 floor8(D8 v) {
  const L8 t = __builtin_convertvector(v, L8);
  return t - (__builtin_convertvector(t, D8) > v ? 1LL : 0LL);
}
__attribute__((always_inline)) inline L8 ceil8(D8 v) {
  const L8 t = __builtin_convertvector(v, L8);
  return t + (__builtin_convertvector(t, D8) < v ? 1LL : 0LL);
}

KINSIM_SIMD_CLONES
void lane_bounds(const float* qx, const float* qy, const float* qz, const Intrinsics& k,
                 double slack, double r, double width, double height, LaneBounds& out) {
  const double afx = std::abs(k.fx) * r, afy = std::abs(k.fy) * r;
  for (int h = 0; h < kRunLanes; h += 8) {
    F8 fx, fy, fz;
    std::memcpy(&fx, qx + h, sizeof fx);
    std::memcpy(&fy, qy + h, sizeof fy);
    std::memcpy(&fz, qz + h, sizeof fz);
    const D8 x = __builtin_convertvector(fx, D8), y = __builtin_convertvector(fy, D8),
             z = __builtin_convertvector(fz, D8);
    /// NaN in any coordinate (an invalid point or the row's padding) makes the sum NaN.
    const L8 finite = x - x + (y - y) + (z - z) == 0.0;
    const D8 zr = z - r;
    const D8 hu = afx * sqrt8(x * x + z * z) / (z * zr);
    const D8 hv = afy * sqrt8(y * y + z * z) / (z * zr);
    const L8 bounded = (zr > 0.0) & (hu < width) & (hv < height);
    const D8 pu = k.fx * x / z + k.cx, pv = k.fy * y / z + k.cy;
    const L8 c0 = floor8(pu - hu - slack), c1 = ceil8(pu + hu + slack);
    const L8 r0 = floor8(pv - hv - slack), r1 = ceil8(pv + hv + slack);
    const L8 state = finite ? (bounded ? 1LL : 2LL) : 0LL;
    std::memcpy(out.c0 + h, &c0, sizeof c0);
    std::memcpy(out.c1 + h, &c1, sizeof c1);
    std::memcpy(out.r0 + h, &r0, sizeof r0);
    std::memcpy(out.r1 + h, &r1, sizeof r1);
    std::memcpy(out.state + h, &state, sizeof state);
  }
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
  const std::size_t row = std::size_t(v) * planes.stride() + CoordinatePlanes::kPad;
  const std::size_t at = row + std::size_t(u0);
  LaneBounds b;
  /// Lanes past the frame's width read the right padding (NaN): invalid.
  lane_bounds(planes.x() + at, planes.y() + at, planes.z() + at, k, slack, double(radius),
              double(planes.width()), double(planes.height()), b);
  for (int lane = 0; lane < kRunLanes; ++lane) {
    if (b.state[lane] == 2) unbounded |= 1u << lane;
    if (b.state[lane] != 1) continue;
    w.du0 = std::min(w.du0, int(b.c0[lane]) - (u0 + lane));
    w.du1 = std::max(w.du1, int(b.c1[lane]) - (u0 + lane));
    w.row0 = std::min(w.row0, int(b.r0[lane]));
    w.row1 = std::max(w.row1, int(b.r1[lane]));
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
