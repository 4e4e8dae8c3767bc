#pragma once
/// Radius neighbourhoods, as PCL's radiusSearch returns them: every valid point within r of a
/// query point (the point itself included), with squared distances, nearest first.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "core/cloud/organized_cloud.hpp"

namespace kinsim::core {

class RadiusSearch {
 public:
  virtual ~RadiusSearch() = default;
  /// Neighbours of cloud point `i` within `radius` (metres). Results are sorted by squared
  /// distance, ties by index, so every search returns them in the same order.
  virtual void radius_search(std::size_t i, float radius, std::vector<int>& indices,
                             std::vector<float>& sqr_distances) const = 0;
};

/// Checks every point: the reference the other searches are tested against, and the search
/// for small unorganized clouds.
class BruteForceSearch final : public RadiusSearch {
 public:
  explicit BruteForceSearch(const std::vector<Eigen::Vector3f>& points) : points_(points) {}
  void radius_search(std::size_t i, float radius, std::vector<int>& indices,
                     std::vector<float>& sqr_distances) const override;

 private:
  const std::vector<Eigen::Vector3f>& points_;
};

}  // namespace kinsim::core
