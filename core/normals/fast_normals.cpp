/// Fast normals: PCA of a pixel window's statistics read in constant time from integral images,
/// with the windows IntegralImageNormalEstimation would use (features/impl/
/// integral_image_normal.hpp): a depth-change mask, a chamfer distance to the nearest edge that
/// caps the window, and a NaN border (BORDER_POLICY_IGNORE).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>

#include "common/parallel.hpp"
#include "core/normals/eigen33.hpp"
#include "core/normals/normal_estimation.hpp"

namespace kinsim::core {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// Sums of the centred coordinates, their products (xx xy xz yy yz zz) and the finite count.
/// Left uninitialised on purpose: the 25 MB table is written once in full, and zeroing it first
/// cost a sixth of the run time.
struct Moments {
  double s[9];
  double n;
};

/// Chamfer distance (pixels) from each pixel to the nearest depth edge or invalid neighbour,
/// computed exactly as PCL does: same mask, same 1 / 1.4 weights, same two raster passes
/// (including PCL's flat-array reads across row ends at the first and last columns).
std::vector<float> edge_distance_map(const OrganizedCloud& cloud, float factor) {
  const std::size_t w = cloud.width, h = cloud.height, size = cloud.size();
  std::vector<unsigned char> mask(size, 255);
  for (std::size_t ri = 0; ri + 1 < h; ++ri) {
    for (std::size_t ci = 0; ci + 1 < w; ++ci) {
      const std::size_t index = ri * w + ci;
      const float depth = cloud.points[index].z();
      const float depth_r = cloud.points[index + 1].z();
      const float depth_d = cloud.points[index + w].z();
      const float change = factor * (std::abs(depth) + 1.0f) * 2.0f;
      if (std::fabs(depth - depth_r) > change || !std::isfinite(depth) || !std::isfinite(depth_r))
        mask[index] = mask[index + 1] = 0;
      if (std::fabs(depth - depth_d) > change || !std::isfinite(depth) || !std::isfinite(depth_d))
        mask[index] = mask[index + w] = 0;
    }
  }
  std::vector<float> d(size);
  for (std::size_t i = 0; i < size; ++i) d[i] = mask[i] == 0 ? 0.0f : float(w + h);
  float* map = d.data();
  for (std::size_t ri = 1; ri < h; ++ri) {
    const float* prev = map + (ri - 1) * w;
    float* cur = map + ri * w;
    for (std::size_t ci = 1; ci < w; ++ci) {
      const float m = std::min(std::min(prev[ci - 1] + 1.4f, prev[ci] + 1.0f),
                               std::min(cur[ci - 1] + 1.0f, prev[ci + 1] + 1.4f));
      if (m < cur[ci]) cur[ci] = m;
    }
  }
  for (std::ptrdiff_t ri = std::ptrdiff_t(h) - 2; ri >= 0; --ri) {
    const float* next = map + (ri + 1) * w;
    float* cur = map + ri * w;
    for (std::ptrdiff_t ci = std::ptrdiff_t(w) - 2; ci >= 0; --ci) {
      const float m = std::min(std::min(next[ci - 1] + 1.4f, next[ci] + 1.0f),
                               std::min(cur[ci + 1] + 1.0f, next[ci + 1] + 1.4f));
      if (m < cur[ci]) cur[ci] = m;
    }
  }
  return d;
}

/// Integral image of Moments, (h+1) x (w+1), I(r, c) = sum over rows < r, columns < c.
/// Rows are summed by one task each, then columns by one task each: the additions happen in
/// the same order for any thread count.
const Moments* integral_moments(const OrganizedCloud& cloud, const Eigen::Vector3d& centre,
                                int threads) {
  const std::size_t w = cloud.width, h = cloud.height, stride = w + 1;
  /// The calling thread keeps its table between frames: a fresh 25 MB allocation costs more in
  /// page faults than filling it does.
  thread_local std::unique_ptr<Moments[]> storage;
  thread_local std::size_t capacity = 0;
  if (capacity < (h + 1) * stride) {
    storage.reset(new Moments[(h + 1) * stride]);
    capacity = (h + 1) * stride;
  }
  Moments* table = storage.get();
  const Moments zero{};
  std::fill(table, table + stride, zero);
  parallel_for(h, threads, [&](std::size_t r) {
    Moments run{};
    Moments* row = &table[(r + 1) * stride];
    row[0] = zero;
    for (std::size_t c = 0; c < w; ++c) {
      const Eigen::Vector3f& p = cloud.points[r * w + c];
      if (p.allFinite()) {
        const double x = p.x() - centre.x(), y = p.y() - centre.y(), z = p.z() - centre.z();
        const double v[9] = {x, y, z, x * x, x * y, x * z, y * y, y * z, z * z};
        for (int k = 0; k < 9; ++k) run.s[k] += v[k];
        run.n += 1;
      }
      row[c + 1] = run;
    }
  });
  parallel_for_chunks(stride, threads, 16, [&](std::size_t c0, std::size_t c1) {
    for (std::size_t r = 1; r <= h; ++r)
      for (std::size_t c = c0; c < c1; ++c) {
        Moments& m = table[r * stride + c];
        const Moments& up = table[(r - 1) * stride + c];
        for (int k = 0; k < 9; ++k) m.s[k] += up.s[k];
        m.n += up.n;
      }
  });
  return table;
}

}  // namespace

NormalCloud estimate_fast_normals(const OrganizedCloud& cloud, const NormalOptions& options) {
  if (!cloud.organized()) throw std::invalid_argument("fast normals need an organized cloud");
  NormalCloud out;
  out.normals.assign(cloud.size(), Eigen::Vector3f::Constant(kNaN));
  out.curvature.assign(cloud.size(), kNaN);
  const int w = cloud.width, h = cloud.height;
  const int border = static_cast<int>(options.normal_smoothing_size);
  if (w <= 2 * border || h <= 2 * border) return out;

  /// Centring on the mean keeps E[xxᵀ] − E[x]E[x]ᵀ well conditioned for distant surfaces.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double count = 0;
  for (const auto& p : cloud.points)
    if (p.allFinite()) centre += p.cast<double>(), count += 1;
  if (count == 0) return out;
  centre /= count;

  const std::vector<float> distance = edge_distance_map(cloud, options.max_depth_change_factor);
  const Moments* table = integral_moments(cloud, centre, options.threads);
  const std::size_t stride = std::size_t(w) + 1;
  const Eigen::Vector3f viewpoint = cloud.viewpoint;

  parallel_for(std::size_t(h - 2 * border), options.threads, [&](std::size_t k) {
    const int ri = border + int(k);
    for (int ci = border; ci < w - border; ++ci) {
      const std::size_t index = std::size_t(ri) * w + ci;
      const Eigen::Vector3f& p = cloud.points[index];
      if (!std::isfinite(p.z())) continue;
      const float smoothing = std::min(distance[index], options.normal_smoothing_size);
      if (!(smoothing > 2.0f)) continue;
      /// PCL's setRectSize(s, s): the window starts s/2 before the pixel and spans s pixels.
      const int s = static_cast<int>(smoothing);
      const std::size_t x0 = ci - s / 2, y0 = ri - s / 2, x1 = x0 + s, y1 = y0 + s;
      const Moments& a = table[y1 * stride + x1];
      const Moments& b = table[y0 * stride + x1];
      const Moments& c = table[y1 * stride + x0];
      const Moments& d = table[y0 * stride + x0];
      const double n = a.n - b.n - c.n + d.n;
      if (n < 3) continue;
      double m[9];
      for (int j = 0; j < 9; ++j) m[j] = (a.s[j] - b.s[j] - c.s[j] + d.s[j]) / n;
      Eigen::Matrix3d cov;
      cov(0, 0) = m[3] - m[0] * m[0];
      cov(0, 1) = cov(1, 0) = m[4] - m[0] * m[1];
      cov(0, 2) = cov(2, 0) = m[5] - m[0] * m[2];
      cov(1, 1) = m[6] - m[1] * m[1];
      cov(1, 2) = cov(2, 1) = m[7] - m[1] * m[2];
      cov(2, 2) = m[8] - m[2] * m[2];
      /// The statistics need double (integral sums of squares); the solve does not, and float
      /// trigonometry costs half as much.
      const Eigen::Matrix3f covf = cov.cast<float>();
      float eigenvalue;
      Eigen::Vector3f normal;
      smallest_eigenpair(covf, eigenvalue, normal);
      if (!normal.allFinite()) continue;
      const float trace = covf.trace();
      if ((viewpoint - p).dot(normal) < 0) normal = -normal;
      out.normals[index] = normal;
      out.curvature[index] = trace != 0 ? std::abs(eigenvalue / trace) : 0.0f;
    }
  });
  return out;
}

}  // namespace kinsim::core
