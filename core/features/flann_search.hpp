#pragma once
/// Radius neighbourhoods in the order PCL's unsorted kd-tree returns them
/// (pcl::search::KdTree(false): FLANN's KDTreeSingleIndex, 15 points per leaf, results in
/// traversal order). CVFHEstimation builds such trees and its region growing depends on that
/// order (it skips the first neighbour of every search, assuming it is the query point), as do
/// the float sums of the normals it recomputes. Only the PCL-compatible CVFH uses this search;
/// it breaks RadiusSearch's sorted-order promise on purpose.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/search/radius_search.hpp"

namespace kinsim::core {

class FlannOrderSearch final : public RadiusSearch {
 public:
  /// `points` must all be finite (PCL's tree would leave the others out and renumber).
  explicit FlannOrderSearch(const std::vector<Eigen::Vector3f>& points);
  ~FlannOrderSearch() override;
  /// The neighbours of point i strictly within `radius` (r² formed as PCL's KdTreeFLANN forms
  /// it), in the tree's traversal order.
  void radius_search(std::size_t i, float radius, std::vector<int>& indices,
                     std::vector<float>& sqr_distances) const override;

 private:
  struct Tree;
  const std::vector<Eigen::Vector3f>& points_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace kinsim::core
