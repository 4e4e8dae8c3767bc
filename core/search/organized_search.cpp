#include "core/search/organized_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/search/sorted_neighbours.hpp"

namespace kinsim::core {

double max_reprojection_error(const OrganizedCloud& cloud, const Intrinsics& k) {
  double worst = 0.0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.valid(i)) continue;
    const Eigen::Vector3d p = cloud.points[i].cast<double>();
    if (p.z() <= 0.0) return std::numeric_limits<double>::infinity();
    const double u = double(i % cloud.width), v = double(i / cloud.width);
    worst = std::max({worst, std::abs(u - (k.fx * p.x() / p.z() + k.cx)),
                      std::abs(v - (k.fy * p.y() / p.z() + k.cy))});
  }
  return worst;
}

FittedIntrinsics estimate_intrinsics(const OrganizedCloud& cloud) {
  /// Two independent linear fits, u = fx·(x/z) + cx and v = fy·(y/z) + cy, in double.
  double n = 0, sa = 0, su = 0, saa = 0, sau = 0, sb = 0, sv = 0, sbb = 0, sbv = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.valid(i) || cloud.points[i].z() <= 0.0f) continue;
    const Eigen::Vector3d p = cloud.points[i].cast<double>();
    const double a = p.x() / p.z(), b = p.y() / p.z();
    const double u = double(i % cloud.width), v = double(i / cloud.width);
    n += 1;
    sa += a, su += u, saa += a * a, sau += a * u;
    sb += b, sv += v, sbb += b * b, sbv += b * v;
  }
  FittedIntrinsics fit;
  const double var_a = n * saa - sa * sa, var_b = n * sbb - sb * sb;
  if (n < 2 || var_a <= 0 || var_b <= 0) {
    fit.max_error_px = std::numeric_limits<double>::infinity();
    return fit;
  }
  fit.intrinsics.fx = (n * sau - sa * su) / var_a;
  fit.intrinsics.cx = (su - fit.intrinsics.fx * sa) / n;
  fit.intrinsics.fy = (n * sbv - sb * sv) / var_b;
  fit.intrinsics.cy = (sv - fit.intrinsics.fy * sb) / n;
  fit.max_error_px = max_reprojection_error(cloud, fit.intrinsics);
  return fit;
}

OrganizedWindowSearch::OrganizedWindowSearch(const OrganizedCloud& cloud)
    : cloud_(cloud), grid_error_px_(max_reprojection_error(cloud, cloud.intrinsics)) {}

namespace {

/// Half-size (pixels) of the window holding every projection of the r-ball around p along one
/// image axis. For q = p + d, |d| ≤ r: |x_q/z_q − x_p/z_p| = |z_p·d_x − x_p·d_z| / (z_q·z_p)
/// ≤ r·√(x_p² + z_p²) / ((z_p − r)·z_p) by Cauchy–Schwarz and z_q ≥ z_p − r. The grid may stray
/// from the model by `error` at both ends, and one more pixel absorbs float rounding of r and p.
/// Returns -1 when no finite bound exists (the ball reaches the camera plane).
int window_half_size(double focal, double lateral, double z, double r, double error, int extent) {
  const double zr = z - r;
  if (!(zr > 0.0) || !std::isfinite(error)) return -1;
  const double h =
      std::abs(focal) * r * std::sqrt(lateral * lateral + z * z) / (z * zr) + 2.0 * error;
  if (!(h < double(extent))) return -1;
  return static_cast<int>(std::ceil(h)) + 1;
}

}  // namespace

PixelWindow OrganizedWindowSearch::window(std::size_t i, float radius) const {
  const Eigen::Vector3f& q = cloud_.points[i];
  const int w = cloud_.width, h = cloud_.height;
  const int u = int(i % w), v = int(i / w);
  const double r = radius;
  const int hu = window_half_size(cloud_.intrinsics.fx, q.x(), q.z(), r, grid_error_px_, w);
  const int hv = window_half_size(cloud_.intrinsics.fy, q.y(), q.z(), r, grid_error_px_, h);
  PixelWindow win;
  win.u0 = hu < 0 ? 0 : std::max(0, u - hu);
  win.u1 = hu < 0 ? w - 1 : std::min(w - 1, u + hu);
  win.v0 = hv < 0 ? 0 : std::max(0, v - hv);
  win.v1 = hv < 0 ? h - 1 : std::min(h - 1, v + hv);
  return win;
}

void OrganizedWindowSearch::radius_search(std::size_t i, float radius, std::vector<int>& indices,
                                          std::vector<float>& sqr_distances) const {
  indices.clear();
  sqr_distances.clear();
  const auto& pts = cloud_.points;
  const Eigen::Vector3f& q = pts[i];
  if (!q.allFinite()) return;
  const PixelWindow win = window(i, radius);
  const std::size_t w = std::size_t(cloud_.width);

  const float r2 = detail::squared_radius(radius);
  thread_local std::vector<std::uint64_t> found;
  found.resize(std::size_t(win.v1 - win.v0 + 1) * std::size_t(win.u1 - win.u0 + 1));
  std::size_t count = 0;
  for (int row = win.v0; row <= win.v1; ++row) {
    const std::size_t base = std::size_t(row) * w;
    for (int col = win.u0; col <= win.u1; ++col) {
      const Eigen::Vector3f& p = pts[base + col];
      /// NaN coordinates fail the comparison, so invalid points drop out without a test;
      /// every key is written and only those inside advance the count (no branch).
      const float d2 = detail::squared_distance(q, p);
      found[count] = detail::neighbour_key(d2, int(base + col));
      count += d2 < r2;
    }
  }
  found.resize(count);
  detail::sort_neighbours(found, indices, sqr_distances);
}

}  // namespace kinsim::core
