#include "recognition/global/chi_square_index.hpp"

#include <algorithm>
#include <stdexcept>
#include <tuple>

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>

namespace kinsim::recognition {

namespace {
using Distance = flann::ChiSquareDistance<float>;
/// Points per leaf; the search is exact whatever the size (it only changes the speed).
constexpr int kLeafSize = 10;
}  // namespace

struct ChiSquareIndex::Tree {
  FeatureRows rows;
  std::unique_ptr<flann::KDTreeSingleIndex<Distance>> index;
};

float chi_square_distance(const float* a, const float* b, std::size_t dims) {
  return Distance()(a, b, dims);
}

ChiSquareIndex::ChiSquareIndex(const FeatureRows& rows) : tree_(std::make_unique<Tree>()) {
  if (rows.rows() == 0) throw std::invalid_argument("ChiSquareIndex: no rows to index");
  for (float v : rows.values)
    if (!(v >= 0))
      throw std::invalid_argument("ChiSquareIndex: a histogram entry is negative or NaN");
  tree_->rows = rows;
  // KDTreeSingleIndex splits at the middle of the widest dimension: no random draw, so the
  // same table gives the same tree.
  tree_->index = std::make_unique<flann::KDTreeSingleIndex<Distance>>(
      flann::Matrix<float>(tree_->rows.values.data(), rows.rows(), rows.dims),
      flann::KDTreeSingleIndexParams(kLeafSize));
  tree_->index->buildIndex();
}

ChiSquareIndex::~ChiSquareIndex() = default;
ChiSquareIndex::ChiSquareIndex(ChiSquareIndex&&) noexcept = default;
ChiSquareIndex& ChiSquareIndex::operator=(ChiSquareIndex&&) noexcept = default;

std::size_t ChiSquareIndex::rows() const {
  return tree_->rows.rows();
}
std::size_t ChiSquareIndex::dims() const {
  return tree_->rows.dims;
}

std::vector<Neighbour> ChiSquareIndex::nearest(const float* query, std::size_t k) const {
  k = std::min(k, rows());
  if (k == 0) return {};
  std::vector<std::size_t> found(k);
  std::vector<float> distances(k);
  flann::Matrix<std::size_t> found_m(found.data(), 1, k);
  flann::Matrix<float> distances_m(distances.data(), 1, k);
  std::vector<float> q(query, query + dims());
  // Unlimited checks, no approximation: the exact k nearest.
  flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED, 0.0f, /*sorted=*/true);
  tree_->index->knnSearch(flann::Matrix<float>(q.data(), 1, dims()), found_m, distances_m, k,
                          params);
  std::vector<Neighbour> out(k);
  for (std::size_t i = 0; i < k; ++i) {
    // Recomputed in one fixed order: the tree's incremental sums may differ in the last bit.
    out[i].index = found[i];
    out[i].distance = chi_square_distance(query, tree_->rows.row(found[i]), dims());
  }
  std::sort(out.begin(), out.end(), [](const Neighbour& a, const Neighbour& b) {
    return std::tie(a.distance, a.index) < std::tie(b.distance, b.index);
  });
  return out;
}

}  // namespace kinsim::recognition
