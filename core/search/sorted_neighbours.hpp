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
/// take a stable LSD radix sort on the distance bits (three 11-bit digits, a digit shared by
/// all keys skipped): linear time, and stability keeps the index order within equal distances.
inline void sort_neighbours(std::vector<std::uint64_t>& keys, std::vector<int>& indices,
                            std::vector<float>& sqr_distances) {
  if (keys.size() < 64) {
    std::sort(keys.begin(), keys.end());
  } else {
    thread_local std::vector<std::uint64_t> scratch;
    scratch.resize(keys.size());
    for (const int shift : {32, 43, 54}) {
      std::uint32_t count[2048] = {};
      for (const std::uint64_t k : keys) ++count[(k >> shift) & 2047];
      if (count[(keys[0] >> shift) & 2047] == keys.size()) continue;
      std::uint32_t sum = 0;
      for (std::uint32_t& c : count) {
        const std::uint32_t n = c;
        c = sum;
        sum += n;
      }
      for (const std::uint64_t k : keys) scratch[count[(k >> shift) & 2047]++] = k;
      keys.swap(scratch);
    }
  }
  indices.resize(keys.size());
  sqr_distances.resize(keys.size());
  for (std::size_t j = 0; j < keys.size(); ++j) {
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
