#include "recognition/segmentation/organized_clusters.hpp"

#include <algorithm>
#include <cmath>

namespace kinsim::recognition {

std::vector<std::vector<std::uint32_t>> organized_euclidean_clusters(
    const core::OrganizedCloud& frame, const std::vector<std::uint32_t>& pixels, double tolerance,
    int min_size, int max_size) {
  const int width = int(frame.width), height = int(frame.height);
  const core::Intrinsics& k = frame.intrinsics;
  constexpr int kOut = -2, kFree = -1;
  std::vector<int> label(frame.size(), kOut);
  // How far a point's projection lies from its own pixel (its depth noise may move it off the
  // pixel's ray): the windows widen by this much, so they hold every neighbour wherever its
  // pixel is.
  double slack = 0;
  for (const std::uint32_t i : pixels) {
    label[i] = kFree;
    const Eigen::Vector3f& p = frame.points[i];
    if (!(p.z() > 0)) continue;
    const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
    slack = std::max(
        {slack, std::abs(u - double(i % frame.width)), std::abs(v - double(i / frame.width))});
  }
  const float r2 = float(tolerance) * float(tolerance);
  std::vector<std::vector<std::uint32_t>> clusters;
  std::vector<std::uint32_t> queue;
  int next = 0;
  for (const std::uint32_t seed : pixels) {
    if (label[seed] != kFree) continue;
    queue.assign(1, seed);
    label[seed] = next;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::uint32_t i = queue[head];
      const Eigen::Vector3f& p = frame.points[i];
      // A point q with |q - p| <= r projects within f sqrt(1 + a^2) r / (z - r) of p's projection
      // (a = x / z; the bound of (dx - a dz) / (z + dz) over dx^2 + dz^2 <= r^2). Nearer than r
      // to the sensor, or behind it: the whole image.
      int u0 = 0, u1 = width - 1, v0 = 0, v1 = height - 1;
      const double z = p.z(), near = z - tolerance;
      if (near > 0) {
        const double a = p.x() / z, b = p.y() / z;
        const double u = k.fx * a + k.cx, v = k.fy * b + k.cy;
        const double du = k.fx * std::sqrt(1 + a * a) * tolerance / near + slack + 1;
        const double dv = k.fy * std::sqrt(1 + b * b) * tolerance / near + slack + 1;
        u0 = std::max(u0, int(std::floor(u - du))), u1 = std::min(u1, int(std::ceil(u + du)));
        v0 = std::max(v0, int(std::floor(v - dv))), v1 = std::min(v1, int(std::ceil(v + dv)));
      }
      for (int row = v0; row <= v1; ++row)
        for (int col = u0; col <= u1; ++col) {
          const std::uint32_t j = std::uint32_t(row * width + col);
          if (label[j] != kFree) continue;
          const Eigen::Vector3f d = frame.points[j] - p;
          if (d.x() * d.x() + d.y() * d.y() + d.z() * d.z() < r2) {
            label[j] = next;
            queue.push_back(j);
          }
        }
    }
    ++next;
    if (queue.size() < std::size_t(min_size) || queue.size() > std::size_t(max_size)) continue;
    std::sort(queue.begin(), queue.end());
    clusters.push_back(queue);
  }
  return clusters;
}

}  // namespace kinsim::recognition
