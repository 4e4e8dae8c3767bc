#include "core/normals/ball_moments.hpp"

#include <cstdint>
#include <cstring>
#include <limits>

#include "common/simd.hpp"
#include "core/search/sorted_neighbours.hpp"

namespace kinsim::core {

namespace {

constexpr std::size_t kLanes = CoordinateGrid::kLanes;

}  // namespace

CoordinateGrid::CoordinateGrid(const OrganizedCloud& cloud)
    : width_(cloud.width),
      height_(cloud.height),
      stride_((std::size_t(cloud.width) + kLanes - 1) / kLanes * kLanes) {
  const std::size_t plane = stride_ * std::size_t(height_);
  /// Three planes and one block of slack to align the first.
  storage_ = std::make_unique<float[]>(3 * plane + kLanes);
  const std::uintptr_t address = reinterpret_cast<std::uintptr_t>(storage_.get());
  const std::size_t skip = (kLanes - (address / sizeof(float)) % kLanes) % kLanes;
  float* x = storage_.get() + skip;
  float* y = x + plane;
  float* z = y + plane;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < height_; ++v)
    for (std::size_t u = 0; u < stride_; ++u) {
      const std::size_t j = std::size_t(v) * stride_ + u;
      if (u < std::size_t(width_)) {
        const Eigen::Vector3f& p = cloud.points[std::size_t(v) * width_ + u];
        x[j] = p.x(), y[j] = p.y(), z[j] = p.z();
      } else {
        x[j] = y[j] = z[j] = nan;
      }
    }
  x_ = x, y_ = y, z_ = z;
}

namespace {

/// kLanes floats (ints); GCC maps the types onto zmm, ymm pairs or xmm quadruples per clone,
/// and the lane arithmetic, hence the result, is the same in all of them.
using Lanes = float __attribute__((vector_size(kLanes * sizeof(float))));
using Counts = int __attribute__((vector_size(kLanes * sizeof(int))));

/// One query's running lane sums.
struct LaneSums {
  Lanes x, y, z, xx, xy, xz, yy, yz, zz;
  Counts n;
};

/// Adds the block's neighbours of q: the distance as FLANN forms it ((dx² + dy²) + dz²), the
/// strict test against r² (NaN points fail it), then masked adds, so lanes outside the ball
/// (and their NaN products) leave the sums exactly as they were.
__attribute__((always_inline)) inline void add_block(LaneSums& s, Lanes px, Lanes py, Lanes pz,
                                                     float qx, float qy, float qz, float r2) {
  const Lanes dx = px - qx, dy = py - qy, dz = pz - qz;
  const Lanes d2 = dx * dx + dy * dy + dz * dz;
  const Counts inside = d2 < r2;
  s.n = inside ? s.n + 1 : s.n;
  s.x = inside ? s.x + dx : s.x;
  s.y = inside ? s.y + dy : s.y;
  s.z = inside ? s.z + dz : s.z;
  s.xx = inside ? s.xx + dx * dx : s.xx;
  s.xy = inside ? s.xy + dx * dy : s.xy;
  s.xz = inside ? s.xz + dx * dz : s.xz;
  s.yy = inside ? s.yy + dy * dy : s.yy;
  s.yz = inside ? s.yz + dy * dz : s.yz;
  s.zz = inside ? s.zz + dz * dz : s.zz;
}

__attribute__((always_inline)) inline float lane_total(const Lanes& v) {
  float t[kLanes];
  std::memcpy(t, &v, sizeof t);
  for (std::size_t w = kLanes / 2; w >= 1; w /= 2)  /// halving: a fixed order
    for (std::size_t i = 0; i < w; ++i) t[i] += t[i + w];
  return t[0];
}

__attribute__((always_inline)) inline BallMoments totals(const LaneSums& s) {
  BallMoments m;
  const Lanes* order[9] = {&s.xx, &s.xy, &s.xz, &s.yy, &s.yz, &s.zz, &s.x, &s.y, &s.z};
  for (int k = 0; k < 9; ++k) m.sums[k] = lane_total(*order[k]);
  int n[kLanes];
  std::memcpy(n, &s.n, sizeof n);
  for (const int c : n) m.count += c;
  return m;
}

/// Visits the footprint's blocks (whole aligned blocks of kLanes columns) in row order.
template <typename Body>
__attribute__((always_inline)) inline void for_each_block(const CoordinateGrid& g,
                                                          const BallRows& rows, Body&& body) {
  constexpr int mask = ~int(kLanes - 1);
  for (int j = 0; j < rows.count; ++j) {
    const std::size_t base = std::size_t(rows.row0 + j) * g.stride();
    const float* x = g.x() + base;
    const float* y = g.y() + base;
    const float* z = g.z() + base;
    for (int c = rows.first[j] & mask; c <= rows.last[j]; c += int(kLanes)) {
      Lanes px, py, pz;
      std::memcpy(&px, x + c, sizeof px);
      std::memcpy(&py, y + c, sizeof py);
      std::memcpy(&pz, z + c, sizeof pz);
      body(px, py, pz);
    }
  }
}

KINSIM_SIMD_CLONES
BallMoments scan_one(const CoordinateGrid& g, const BallRows& rows, float qx, float qy, float qz,
                     float r2) {
  LaneSums s{};
  for_each_block(g, rows,
                 [&](Lanes px, Lanes py, Lanes pz) { add_block(s, px, py, pz, qx, qy, qz, r2); });
  return totals(s);
}

KINSIM_SIMD_CLONES
void scan_pair(const CoordinateGrid& g, const BallRows& rows, const float* q0, const float* q1,
               float r2, BallMoments& m0, BallMoments& m1) {
  LaneSums s0{}, s1{};
  for_each_block(g, rows, [&](Lanes px, Lanes py, Lanes pz) {
    add_block(s0, px, py, pz, q0[0], q0[1], q0[2], r2);
    add_block(s1, px, py, pz, q1[0], q1[1], q1[2], r2);
  });
  m0 = totals(s0);
  m1 = totals(s1);
}

}  // namespace

BallMoments ball_moments(const CoordinateGrid& grid, const Eigen::Vector3f& q, float radius,
                         const BallRows& rows) {
  return scan_one(grid, rows, q.x(), q.y(), q.z(), detail::squared_radius(radius));
}

void ball_moments_pair(const CoordinateGrid& grid, const Eigen::Vector3f& q0,
                       const Eigen::Vector3f& q1, float radius, const BallRows& rows,
                       BallMoments& m0, BallMoments& m1) {
  scan_pair(grid, rows, q0.data(), q1.data(), detail::squared_radius(radius), m0, m1);
}

}  // namespace kinsim::core
