/// Fast normals: PCA of a pixel window's statistics read in constant time from integral images,
/// with the windows IntegralImageNormalEstimation would use (features/impl/
/// integral_image_normal.hpp): a depth-change mask, a chamfer distance to the nearest edge that
/// caps the window, and a NaN border (BORDER_POLICY_IGNORE).
///
/// The image is cut into bands of a fixed number of rows, one task each. A band keeps only the
/// integral-image rows its current output row's windows reach (a ring of smoothing size + 1
/// rows, in cache), centred on the band's own mean, and solves each output row's covariances
/// in one vectorized batch. The band height is a constant, so the sums, and hence every bit of
/// the result, are the same for any thread count.

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "common/parallel.hpp"
#include "common/simd.hpp"
#include "core/normals/depth_edge_distance.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/normals/smallest_eigenpairs.hpp"

namespace kinsim::core {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// Output rows per band: enough to amortise the band's halo (the smoothing window's rows and
/// the edge distance's ⌈size⌉ + 1 rows either side), small enough for a few bands per thread.
constexpr int kBandRows = 32;

/// Sums of the centred coordinates (x y z), their products (xx xy xz yy yz zz) and the finite
/// count, over a rectangle of pixels.
struct Moments {
  double v[10];
};

/// A band's working set, kept by each thread between bands and frames.
struct BandScratch {
  std::vector<float> distance;  ///< edge distance, capped, of the band's rows
  std::vector<Moments> ring;    ///< integral rows I(y), y − y0 modulo ring_rows
  std::vector<double> xx, xy, xz, yy, yz, zz;
  std::vector<int> column;                  ///< the pixel of each batch entry
  std::vector<const Moments*> window_rows;  ///< the ring rows an output row's windows reach
  std::vector<float> nx, ny, nz, curvature;

  void reserve(std::size_t w, std::size_t ring_rows) {
    distance.resize(std::size_t(kBandRows) * w);
    ring.resize(ring_rows * (w + 1));
    for (auto* a : {&xx, &xy, &xz, &yy, &yz, &zz}) a->resize(w);
    column.resize(w);
    for (auto* a : {&nx, &ny, &nz, &curvature}) a->resize(w);
  }
};

/// Mean of the finite points of rows [r0, r1), the origin of a band's sums: centring keeps
/// E[xxᵀ] − E[x]E[x]ᵀ well conditioned for distant surfaces.
Eigen::Vector3d band_centre(const OrganizedCloud& cloud, int r0, int r1) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double count = 0;
  const std::size_t end = std::size_t(r1) * cloud.width;
  for (std::size_t i = std::size_t(r0) * cloud.width; i < end; ++i)
    if (cloud.points[i].allFinite()) sum += cloud.points[i].cast<double>(), count += 1;
  return count > 0 ? Eigen::Vector3d(sum / count) : sum;
}

/// I(y + 1) = I(y) + the running sums of row y; entry 0 of each integral row is zero.
KINSIM_SIMD_CLONES
void add_integral_row(const OrganizedCloud& cloud, int y, const Eigen::Vector3d& centre,
                      const Moments* above, Moments* row) {
  const Eigen::Vector3f* p = cloud.points.data() + std::size_t(y) * cloud.width;
  double run[10] = {};
  row[0] = Moments{};
  for (int c = 0; c < cloud.width; ++c) {
    const bool finite = p[c].allFinite();
    const double x = finite ? p[c].x() - centre.x() : 0.0;
    const double yv = finite ? p[c].y() - centre.y() : 0.0;
    const double z = finite ? p[c].z() - centre.z() : 0.0;
    const double add[10] = {x,     yv,      z,      x * x, x * yv,
                            x * z, yv * yv, yv * z, z * z, finite ? 1.0 : 0.0};
    for (int k = 0; k < 10; ++k) {
      run[k] += add[k];
      row[c + 1].v[k] = above[c + 1].v[k] + run[k];
    }
  }
}

void fill_nan(NormalCloud& out, std::size_t begin, std::size_t end) {
  std::fill(out.normals.begin() + std::ptrdiff_t(begin), out.normals.begin() + std::ptrdiff_t(end),
            Eigen::Vector3f::Constant(kNaN));
  std::fill(out.curvature.begin() + std::ptrdiff_t(begin),
            out.curvature.begin() + std::ptrdiff_t(end), kNaN);
}

/// Normals of output rows [r0, r1) (all inside the border).
void band_normals(const OrganizedCloud& cloud, const NormalOptions& options, int r0, int r1,
                  NormalCloud& out) {
  const int w = cloud.width;
  const float size = options.normal_smoothing_size;
  const int border = int(size), half_before = border / 2, half_after = border - border / 2;
  const int ring_rows = border + 1;
  thread_local BandScratch s;
  s.reserve(std::size_t(w), std::size_t(ring_rows));

  depth_edge_distance(cloud, options.max_depth_change_factor, size, r0, r1, s.distance.data());
  const int y0 = r0 - half_before;
  const Eigen::Vector3d centre = band_centre(cloud, y0, r1 - 1 + half_after);
  const std::size_t stride = std::size_t(w) + 1;
  auto integral = [&](int y) { return s.ring.data() + std::size_t((y - y0) % ring_rows) * stride; };
  std::fill_n(integral(y0), stride, Moments{});
  int built = y0;  ///< the last integral row in the ring
  const Eigen::Vector3f viewpoint = cloud.viewpoint;

  std::vector<const Moments*>& window_rows = s.window_rows;
  window_rows.resize(std::size_t(ring_rows));
  for (int ri = r0; ri < r1; ++ri) {
    for (; built < ri + half_after; ++built)
      add_integral_row(cloud, built, centre, integral(built), integral(built + 1));
    /// Integral rows ri − border/2 ... ri + ⌈border/2⌉, looked up once per row, not per pixel.
    for (int k = 0; k < ring_rows; ++k)
      window_rows[std::size_t(k)] = integral(ri - half_before + k);
    const std::size_t row = std::size_t(ri) * w;
    const float* distance = s.distance.data() + std::size_t(ri - r0) * w;
    fill_nan(out, row, row + std::size_t(border));
    fill_nan(out, row + std::size_t(w - border), row + std::size_t(w));

    /// The covariance of each defined pixel's window, gathered into one batch.
    std::size_t count = 0;
    for (int ci = border; ci < w - border; ++ci) {
      out.normals[row + ci] = Eigen::Vector3f::Constant(kNaN);
      out.curvature[row + ci] = kNaN;
      if (!std::isfinite(cloud.points[row + ci].z())) continue;
      const float smoothing = std::min(distance[ci], size);
      if (!(smoothing > 2.0f)) continue;
      /// PCL's setRectSize(s, s): the window starts s/2 before the pixel and spans s pixels.
      const int side = static_cast<int>(smoothing);
      const int x0 = ci - side / 2, top = ri - side / 2, x1 = x0 + side;
      const Moments* upper = window_rows[std::size_t(top - ri + half_before)];
      const Moments* lower = window_rows[std::size_t(top + side - ri + half_before)];
      const Moments &a = lower[x1], &b = upper[x1], &c = lower[x0], &d = upper[x0];
      double m[10];
      for (int k = 0; k < 10; ++k) m[k] = a.v[k] - b.v[k] - c.v[k] + d.v[k];
      if (m[9] < 3) continue;
      const double inv_n = 1.0 / m[9];
      for (int k = 0; k < 9; ++k) m[k] *= inv_n;
      s.xx[count] = m[3] - m[0] * m[0];
      s.xy[count] = m[4] - m[0] * m[1];
      s.xz[count] = m[5] - m[0] * m[2];
      s.yy[count] = m[6] - m[1] * m[1];
      s.yz[count] = m[7] - m[1] * m[2];
      s.zz[count] = m[8] - m[2] * m[2];
      s.column[count++] = ci;
    }
    smallest_eigenpairs(
        {s.xx.data(), s.xy.data(), s.xz.data(), s.yy.data(), s.yz.data(), s.zz.data()}, count,
        {s.nx.data(), s.ny.data(), s.nz.data(), s.curvature.data()});
    for (std::size_t k = 0; k < count; ++k) {
      Eigen::Vector3f normal(s.nx[k], s.ny[k], s.nz[k]);
      if (!normal.allFinite()) continue;
      const std::size_t index = row + std::size_t(s.column[k]);
      if ((viewpoint - cloud.points[index]).dot(normal) < 0) normal = -normal;
      out.normals[index] = normal;
      out.curvature[index] = s.curvature[k];
    }
  }
}

}  // namespace

NormalCloud estimate_fast_normals(const OrganizedCloud& cloud, const NormalOptions& options) {
  if (!cloud.organized()) throw std::invalid_argument("fast normals need an organized cloud");
  NormalCloud out;
  /// Every entry is written below, by the band that owns its row.
  out.normals.resize(cloud.size());
  out.curvature.resize(cloud.size());
  const int w = cloud.width, h = cloud.height;
  const int border = static_cast<int>(options.normal_smoothing_size);
  if (w <= 2 * border || h <= 2 * border) {
    fill_nan(out, 0, cloud.size());
    return out;
  }
  const std::size_t bands = (std::size_t(h) + kBandRows - 1) / kBandRows;
  parallel_for(bands, options.threads, [&](std::size_t k) {
    const int r0 = int(k) * kBandRows, r1 = std::min(h, r0 + kBandRows);
    const int a = std::max(r0, border), b = std::min(r1, h - border);
    if (a >= b) {
      fill_nan(out, std::size_t(r0) * w, std::size_t(r1) * w);
      return;
    }
    fill_nan(out, std::size_t(r0) * w, std::size_t(a) * w);
    fill_nan(out, std::size_t(b) * w, std::size_t(r1) * w);
    band_normals(cloud, options, a, b, out);
  });
  return out;
}

}  // namespace kinsim::core
