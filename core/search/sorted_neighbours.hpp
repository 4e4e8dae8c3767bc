#pragma once
/// The neighbour order every search returns: squared distance, ties by index. PCL's kd-tree
/// radius search sorts the same way (FLANN's sorted RadiusResultSet), and the float covariance
/// sums depend on the order.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include <Eigen/Core>

namespace kinsim::core::detail {

/// A non-negative float's bits order like the float, so (distance, index) packs into one
/// integer key whose order is the lexicographic one: sorting integers is several times faster
/// than sorting pairs, and dense neighbourhoods hold thousands of points.
inline std::uint64_t neighbour_key(float sqr_distance, int index) {
  std::uint32_t bits;
  std::memcpy(&bits, &sqr_distance, 4);
  return (std::uint64_t(bits) << 32) | std::uint32_t(index);
}

/// Orders `keys` (gathered in increasing index order) by distance, ties by index. Large sets
/// are distributed into as many buckets as keys by their distance scaled to the largest
/// (a monotone map, so a bucket's keys all precede the next bucket's), then one insertion pass
/// orders the few keys within each bucket: a neighbourhood's squared distances spread almost
/// evenly over [0, r²) (a surface's area within distance ρ grows as ρ²), so this is linear
/// time, and the full keys make the order exactly the lexicographic one.
inline void sort_neighbours(std::vector<std::uint64_t>& keys, std::vector<int>& indices,
                            std::vector<float>& sqr_distances) {
  const std::size_t n = keys.size();
  if (n < 16) {
    std::sort(keys.begin(), keys.end());
  } else {
    std::uint32_t largest = 0;
    for (const std::uint64_t k : keys) largest = std::max(largest, std::uint32_t(k >> 32));
    float max_d2;
    std::memcpy(&max_d2, &largest, 4);
    /// All distances 0: the keys are in index order already.
    if (max_d2 > 0.0f) {
      thread_local std::vector<std::uint64_t> scratch;
      thread_local std::vector<std::uint32_t> start;
      scratch.resize(n);
      start.assign(n + 1, 0);
      const float scale = float(n) / max_d2;
      const auto bucket = [&](std::uint64_t k) {
        const std::uint32_t bits = std::uint32_t(k >> 32);
        float d2;
        std::memcpy(&d2, &bits, 4);
        return std::min(std::size_t(d2 * scale), n - 1);
      };
      for (const std::uint64_t k : keys) ++start[bucket(k) + 1];
      for (std::size_t b = 1; b <= n; ++b) start[b] += start[b - 1];
      for (const std::uint64_t k : keys) scratch[start[bucket(k)]++] = k;
      for (std::size_t j = 1; j < n; ++j) {
        const std::uint64_t k = scratch[j];
        std::size_t i = j;
        for (; i > 0 && scratch[i - 1] > k; --i) scratch[i] = scratch[i - 1];
        scratch[i] = k;
      }
      keys.swap(scratch);
    }
  }
  indices.resize(n);
  sqr_distances.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::uint32_t bits = std::uint32_t(keys[j] >> 32);
    std::memcpy(&sqr_distances[j], &bits, 4);
    indices[j] = int(std::uint32_t(keys[j]));
  }
}

/// Squared distance as FLANN's L2_Simple forms it: ((dx² + dy²) + dz²) in float.
inline float squared_distance(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const float dx = a.x() - b.x(), dy = a.y() - b.y(), dz = a.z() - b.z();
  return dx * dx + dy * dy + dz * dz;
}

/// r² as PCL's KdTreeFLANN forms it from its double radius; a neighbour is strictly inside.
inline float squared_radius(float radius) {
  return static_cast<float>(static_cast<double>(radius) * static_cast<double>(radius));
}

}  // namespace kinsim::core::detail
