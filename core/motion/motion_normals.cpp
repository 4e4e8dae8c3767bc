#include "core/motion/motion_normals.hpp"

#include <algorithm>
#include <cmath>

namespace kinsim::core {

namespace {

/// Mirrored index into [0, n): ... 1 0 | 0 1 ... n-1 | n-1 n-2 ...
int mirror(int x, int n) {
  if (x < 0) return std::min(n - 1, -x - 1);
  if (x >= n) return std::max(0, 2 * n - x - 1);
  return x;
}

}  // namespace

NormalCloud estimate_motion_normals(const OrganizedCloud& cloud, const NormalOptions& options) {
  const int W = cloud.width, H = cloud.height;
  const int pad = std::min({int(std::ceil(options.normal_smoothing_size)) + 1, W, H});
  OrganizedCloud padded;
  padded.width = W + 2 * pad;
  padded.height = H + 2 * pad;
  padded.intrinsics = cloud.intrinsics;
  padded.intrinsics.cx += pad;
  padded.intrinsics.cy += pad;
  padded.viewpoint = cloud.viewpoint;
  padded.points.resize(std::size_t(padded.width) * std::size_t(padded.height));
  for (int v = 0; v < padded.height; ++v) {
    const Eigen::Vector3f* src = cloud.points.data() + std::size_t(mirror(v - pad, H)) * W;
    Eigen::Vector3f* dst = padded.points.data() + std::size_t(v) * padded.width;
    for (int u = 0; u < padded.width; ++u) dst[u] = src[mirror(u - pad, W)];
  }
  NormalOptions fast = options;
  fast.method = NormalMethod::kFast;
  const NormalCloud all = estimate_fast_normals(padded, fast);

  NormalCloud out;
  out.normals.resize(cloud.size());
  out.curvature.resize(cloud.size());
  for (int v = 0; v < H; ++v) {
    const std::size_t from = std::size_t(v + pad) * padded.width + pad, to = std::size_t(v) * W;
    std::copy_n(all.normals.begin() + std::ptrdiff_t(from), W,
                out.normals.begin() + std::ptrdiff_t(to));
    std::copy_n(all.curvature.begin() + std::ptrdiff_t(from), W,
                out.curvature.begin() + std::ptrdiff_t(to));
  }
  return out;
}

}  // namespace kinsim::core
