#include "core/normals/ball_footprint.hpp"

#include <algorithm>
#include <cmath>

#include "common/simd.hpp"

namespace kinsim::core {

namespace {

/// The float distance test |p − q|² < float(r²) can accept a point up to a few float ulps
/// beyond r; the footprint is built for a radius widened well past that (and past the double
/// rounding of the geometry below), so no accepted point falls outside it.
constexpr double kRadiusSlack = 1e-5;
/// Pixels added on every side for the double rounding of the projections.
constexpr double kPixelSlack = 1e-3;

/// The ellipse of normalized image coordinates (a, b) = (x/z, y/z) whose rays meet the ball
/// |p − q| ≤ r, with q_z > r. A ray (a, b, 1) meets it when (q·d)² ≥ s·|d|², s = |q|² − r²;
/// for fixed b, with t = q_y·b + q_z and m = q_y² + q_z² − r², that holds for
/// a ∈ [(q_x·t − √(s·g)) / m, (q_x·t + √(s·g)) / m], g = t² − m·(1 + b²), when g ≥ 0.
struct BallEllipse {
  double qx, qy, qz, s, m;
  double b_right, b_left;  ///< b of the ellipse's rightmost and leftmost points
  double b_min, b_max;     ///< its extent in b
};

BallEllipse ball_ellipse(double qx, double qy, double qz, double r) {
  BallEllipse e{qx, qy, qz, qx * qx + qy * qy + qz * qz - r * r, qy * qy + qz * qz - r * r, 0,
                0,  0,  0};
  /// The extreme a are where planes through the optical centre that contain the y axis touch
  /// the ball; their tangent points sit at height q_y and depth L·cos θ±, L the tangent length
  /// in the xz plane. Likewise the extreme b, with the roles of x and y swapped.
  const double rho2 = qx * qx + qz * qz, l = std::sqrt(rho2 - r * r);
  e.b_right = qy * rho2 / (l * (qz * l - qx * r));
  e.b_left = qy * rho2 / (l * (qz * l + qx * r));
  const double lb = std::sqrt(e.m);
  e.b_min = (qy * lb - qz * r) / (qz * lb + qy * r);
  e.b_max = (qy * lb + qz * r) / (qz * lb - qy * r);
  return e;
}

/// Column spans of `rows` rows from row0, clipped to the frame. Per row the ellipse meets the strip
/// of b that the row's pixels can project to; the a-extent of that convex slice is reached at the b
/// nearest to the ellipse's rightmost (leftmost) point, where the upper (lower) root is largest
/// (smallest). Straight-line double arithmetic, so the compiler vectorizes it over rows.
/// Rows are computed in whole blocks of kRowBlock (the arrays are padded), so the vector loop
/// covers them all and the scalar remainder never runs.
constexpr int kRowBlock = 8;

KINSIM_SIMD_CLONES
void row_spans(const BallEllipse& e, const Intrinsics& k, double error, int width, double row0,
               int rows, int* __restrict first, int* __restrict last) {
  const double slack = error + kPixelSlack;
  const double qx = e.qx, qy = e.qy, qz = e.qz, s = e.s, m = e.m, inv_m = 1.0 / e.m;
  const double b_right = e.b_right, b_left = e.b_left;
  const double fx = k.fx, inv_fy = 1.0 / k.fy, cx = k.cx, cy = k.cy;
  /// Reciprocals round differently from divisions; the slack covers that by far.
  for (int j = 0; j < rows; ++j) {
    const double row = row0 + double(j);
    const double bs0 = (row - slack - cy) * inv_fy, bs1 = (row + slack - cy) * inv_fy;
    const double b0 = std::min(bs0, bs1), b1 = std::max(bs0, bs1);
    const double br = std::min(std::max(b_right, b0), b1);
    const double bl = std::min(std::max(b_left, b0), b1);
    const double tr = qy * br + qz, tl = qy * bl + qz;
    const double gr = tr * tr - m * (1.0 + br * br), gl = tl * tl - m * (1.0 + bl * bl);
    const double a_hi = (qx * tr + std::sqrt(s * std::max(gr, 0.0))) * inv_m;
    const double a_lo = (qx * tl - std::sqrt(s * std::max(gl, 0.0))) * inv_m;
    const double ua = fx * a_lo + cx, ub = fx * a_hi + cx;
    const bool empty = gr < 0.0 || gl < 0.0;
    /// Clamped to the frame before the conversion, so no value overflows an int.
    const double u0 = std::max(std::min(ua, ub) - slack, 0.0);
    const double u1 = std::min(std::max(ua, ub) + slack, double(width - 1));
    first[j] = empty ? 0 : int(std::ceil(u0));
    last[j] = empty ? -1 : int(std::floor(u1));
  }
}

}  // namespace

BallFootprint::BallFootprint(const Intrinsics& intrinsics, double grid_error_px, int width,
                             int height)
    : k_(intrinsics), error_(grid_error_px), width_(width), height_(height) {}

void BallFootprint::rows(const Eigen::Vector3f& q, float radius, BallRows& out) const {
  rows(q.cast<double>(), double(radius), out);
}

void BallFootprint::rows(const Eigen::Vector3d& q, double radius, BallRows& out) const {
  const double r = radius * (1.0 + kRadiusSlack);
  const bool bounded = std::isfinite(error_) && q.z() > r && k_.fx != 0 && k_.fy != 0;
  if (!bounded) {
    out.row0 = 0;
    out.count = height_;
    out.first.assign(std::size_t(height_), 0);
    out.last.assign(std::size_t(height_), width_ - 1);
    return;
  }
  const BallEllipse e = ball_ellipse(q.x(), q.y(), q.z(), r);
  const double slack = error_ + kPixelSlack;
  const double va = k_.fy * e.b_min + k_.cy, vb = k_.fy * e.b_max + k_.cy;
  const double v0 = std::max(std::min(va, vb) - slack, -1.0);
  const double v1 = std::min(std::max(va, vb) + slack, double(height_));
  const int row0 = std::max(0, int(std::ceil(v0)));
  const int row1 = std::min(height_ - 1, int(std::floor(v1)));
  const int rows = std::max(0, row1 - row0 + 1);
  const std::size_t padded = std::size_t(rows + kRowBlock - 1) / kRowBlock * kRowBlock;
  out.first.resize(padded);
  out.last.resize(padded);
  out.row0 = row0;
  out.count = rows;
  row_spans(e, k_, error_, width_, double(row0), int(padded), out.first.data(), out.last.data());
}

}  // namespace kinsim::core
