#pragma once
/// k-means clustering of descriptor rows (Lloyd's iterations from a k-means++ start), the
/// unsupervised half of Bedkowski's per-point shape classes (§4.2: PFH signatures clustered,
/// each cluster a shape class). Seeded, and the same result for any thread count: assignments
/// are per row, centroids are summed in row order on one thread.

#include <cstdint>
#include <vector>

#include "recognition/svm/feature_rows.hpp"

namespace kinsim::recognition {

struct KMeansOptions {
  int k = 16;
  int max_iterations = 100;  ///< Lloyd iterations; stops earlier when no assignment changes
  std::uint64_t seed = 1;    ///< k-means++ draws
  int threads = 0;           ///< 0: all cores
};

class KMeans {
 public:
  /// Clusters `rows` (at least k rows, k >= 1). Throws std::invalid_argument otherwise.
  static KMeans fit(const FeatureRows& rows, const KMeansOptions& options = {});

  /// Index of the centroid nearest to `row` (squared Euclidean distance; ties: lowest index).
  int nearest(const float* row) const;
  std::vector<int> assign(const FeatureRows& rows, int threads = 0) const;

  int k() const { return static_cast<int>(centroids_.rows()); }
  const FeatureRows& centroids() const { return centroids_; }
  int iterations() const { return iterations_; }
  /// Sum of squared distances of the training rows to their centroids after the last iteration.
  double inertia() const { return inertia_; }

 private:
  FeatureRows centroids_;
  int iterations_ = 0;
  double inertia_ = 0;
};

}  // namespace kinsim::recognition
