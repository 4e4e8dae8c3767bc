#pragma once
/// Nearest descriptors by the chi-square distance, on a FLANN kd-tree (Kebüde; PCL's VFH
/// tutorial: flann::ChiSquareDistance). The tree is FLANN's single exact kd-tree searched
/// without a check limit, so the answer is the true k nearest: a stored row finds itself first,
/// at distance 0.

#include <cstddef>
#include <memory>
#include <vector>

#include "recognition/svm/feature_rows.hpp"

namespace kinsim::recognition {

struct Neighbour {
  std::size_t index = 0;  ///< row of the indexed table
  float distance = 0;     ///< sum over bins of (a − b)² / (a + b), bins with a + b = 0 skipped
};

/// The chi-square distance as FLANN computes it (no factor 1/2).
float chi_square_distance(const float* a, const float* b, std::size_t dims);

class ChiSquareIndex {
 public:
  /// Indexes a copy of `rows` (at least one row; entries must be >= 0, as histograms are).
  explicit ChiSquareIndex(const FeatureRows& rows);
  ~ChiSquareIndex();
  ChiSquareIndex(ChiSquareIndex&&) noexcept;
  ChiSquareIndex& operator=(ChiSquareIndex&&) noexcept;

  /// The min(k, rows) nearest rows, nearest first, ties by row.
  std::vector<Neighbour> nearest(const float* query, std::size_t k) const;

  std::size_t rows() const;
  std::size_t dims() const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace kinsim::recognition
