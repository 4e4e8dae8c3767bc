/// FLANN's KDTreeSingleIndex as pcl::KdTreeFLANN sets it up: the xyz of every point packed in
/// order, L2_Simple distances, leaf size 15, exact search (eps 0), unsorted radius results.

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>

#include "core/features/flann_search.hpp"
#include "core/search/sorted_neighbours.hpp"

namespace kinsim::core {

struct FlannOrderSearch::Tree {
  std::vector<float> xyz;
  std::unique_ptr<flann::KDTreeSingleIndex<flann::L2_Simple<float>>> index;
};

FlannOrderSearch::FlannOrderSearch(const std::vector<Eigen::Vector3f>& points)
    : points_(points), tree_(std::make_unique<Tree>()) {
  tree_->xyz.reserve(points.size() * 3);
  for (const Eigen::Vector3f& p : points)
    tree_->xyz.insert(tree_->xyz.end(), {p.x(), p.y(), p.z()});
  if (points.empty()) return;
  tree_->index = std::make_unique<flann::KDTreeSingleIndex<flann::L2_Simple<float>>>(
      flann::Matrix<float>(tree_->xyz.data(), points.size(), 3),
      flann::KDTreeSingleIndexParams(15));
  tree_->index->buildIndex();
}

FlannOrderSearch::~FlannOrderSearch() = default;

void FlannOrderSearch::radius_search(std::size_t i, float radius, std::vector<int>& indices,
                                     std::vector<float>& sqr_distances) const {
  indices.clear();
  sqr_distances.clear();
  if (!tree_->index) return;
  float query[3] = {points_[i].x(), points_[i].y(), points_[i].z()};
  flann::SearchParams params(-1, 0.0f, /*sorted=*/false);
  params.max_neighbors = -1;
  std::vector<std::vector<std::size_t>> found;
  std::vector<std::vector<float>> d2;
  tree_->index->radiusSearch(flann::Matrix<float>(query, 1, 3), found, d2,
                             detail::squared_radius(radius), params);
  indices.assign(found[0].begin(), found[0].end());
  sqr_distances = std::move(d2[0]);
}

}  // namespace kinsim::core
