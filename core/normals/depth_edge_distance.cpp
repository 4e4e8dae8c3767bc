#include "core/normals/depth_edge_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace kinsim::core {

namespace {
constexpr float kMax = std::numeric_limits<float>::max();
}  // namespace

void depth_edge_distance(const OrganizedCloud& cloud, float factor, float cap, int row_begin,
                         int row_end, float* out) {
  const int w = cloud.width, h = cloud.height;
  const int halo = int(std::ceil(cap)) + 1;
  const int a = std::max(0, row_begin - halo), b = std::min(h, row_end + halo);
  const std::size_t rows = std::size_t(b - a);
  thread_local std::vector<unsigned char> mask;
  thread_local std::vector<float> map;
  mask.assign((rows + 2) * std::size_t(w), 255);
  map.resize(rows * std::size_t(w));

  /// PCL's mask: each pixel compares itself with its right and lower neighbours and clears
  /// both on an edge. Rows [a − 1, b) decide rows [a, b); local mask row 0 is image row a − 1.
  /// The comparisons are taken first, branch-free, so that the loops vectorize.
  auto local = [&](int r) { return mask.data() + std::size_t(r - a + 1) * w; };
  thread_local std::vector<unsigned char> right_edges, down_edges;
  right_edges.resize(std::size_t(w));
  down_edges.resize(std::size_t(w));
  /// Plain pointers: a char store through the vectors could alias their own data pointers.
  unsigned char* __restrict right = right_edges.data();
  unsigned char* __restrict down = down_edges.data();
  for (int ri = std::max(0, a - 1); w > 1 && ri < std::min(b, h - 1); ++ri) {
    const Eigen::Vector3f* p = cloud.points.data() + std::size_t(ri) * w;
    for (int ci = 0; ci + 1 < w; ++ci) {
      const float depth = p[ci].z(), depth_r = p[ci + 1].z(), depth_d = p[ci + w].z();
      const float change = factor * (std::abs(depth) + 1.0f) * 2.0f;
      /// PCL's |Δ| > change || !finite(depth) || !finite(other): NaN fails every <=, and
      /// |v| <= FLT_MAX is isfinite(v).
      const bool finite = std::abs(depth) <= kMax;
      right[ci] = !((std::abs(depth - depth_r) <= change) & finite & (std::abs(depth_r) <= kMax));
      down[ci] = !((std::abs(depth - depth_d) <= change) & finite & (std::abs(depth_d) <= kMax));
    }
    unsigned char* __restrict m = local(ri);
    unsigned char* __restrict below = m + w;
    m[0] &= (right[0] | down[0]) ? 0 : 255;
    for (int ci = 1; ci + 1 < w; ++ci) m[ci] &= (right[ci] | down[ci] | right[ci - 1]) ? 0 : 255;
    m[w - 1] &= right[w - 2] ? 0 : 255;
    for (int ci = 0; ci + 1 < w; ++ci) below[ci] &= down[ci] ? 0 : 255;
  }
  /// Initialising with min(w + h, cap) instead of PCL's w + h gives min(d, cap) everywhere:
  /// min and + 1 commute with the cap.
  const float init = std::min(float(w + h), cap);
  const unsigned char* m = local(a);
  for (std::size_t i = 0; i < map.size(); ++i) map[i] = m[i] == 0 ? 0.0f : init;

  /// Forward pass (down and right), the first row left as it is (the image's row 0 in PCL;
  /// otherwise a halo row). The terms from the row above do not depend on the left neighbour,
  /// so they are taken first, in a loop that vectorizes; min is exact, so the order of the
  /// minima does not change the result. prev[w] is cur[0], as in PCL's flat reads.
  float* d = map.data();
  for (std::size_t r = 1; r < rows; ++r) {
    const float* prev = d + (r - 1) * w;
    float* cur = d + r * w;
    for (int ci = 1; ci < w; ++ci)
      cur[ci] = std::min(std::min(cur[ci], std::min(prev[ci - 1] + 1.4f, prev[ci] + 1.0f)),
                         prev[ci + 1] + 1.4f);
    for (int ci = 1; ci < w; ++ci) cur[ci] = std::min(cur[ci], cur[ci - 1] + 1.0f);
  }
  /// Backward pass (up and left), the last row left as it is; next[-1] is cur[w − 1].
  for (std::ptrdiff_t r = std::ptrdiff_t(rows) - 2; r >= 0; --r) {
    const float* next = d + (r + 1) * w;
    float* cur = d + r * w;
    for (int ci = 0; ci + 1 < w; ++ci)
      cur[ci] = std::min(std::min(cur[ci], std::min(next[ci - 1] + 1.4f, next[ci] + 1.0f)),
                         next[ci + 1] + 1.4f);
    for (int ci = w - 2; ci >= 0; --ci) cur[ci] = std::min(cur[ci], cur[ci + 1] + 1.0f);
  }
  std::copy_n(d + std::size_t(row_begin - a) * w, std::size_t(row_end - row_begin) * w, out);
}

}  // namespace kinsim::core
