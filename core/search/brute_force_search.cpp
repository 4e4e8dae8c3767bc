#include <cstdint>

#include "core/search/radius_search.hpp"
#include "core/search/sorted_neighbours.hpp"

namespace kinsim::core {

void BruteForceSearch::radius_search(std::size_t i, float radius, std::vector<int>& indices,
                                     std::vector<float>& sqr_distances) const {
  indices.clear();
  sqr_distances.clear();
  const Eigen::Vector3f& q = points_[i];
  if (!q.allFinite()) return;
  const float r2 = detail::squared_radius(radius);
  std::vector<std::uint64_t> found;
  for (std::size_t j = 0; j < points_.size(); ++j) {
    if (!points_[j].allFinite()) continue;
    const float d2 = detail::squared_distance(q, points_[j]);
    if (d2 < r2) found.push_back(detail::neighbour_key(d2, static_cast<int>(j)));
  }
  detail::sort_neighbours(found, indices, sqr_distances);
}

}  // namespace kinsim::core
