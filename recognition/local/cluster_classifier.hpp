#pragma once
/// Bedkowski's per-point shape classes from unsupervised clusters: k-means on the training
/// descriptors, then each cluster named after the class most of its training rows carry
/// (majority vote; ties to the lower label). A cluster no training row fell into answers -1.

#include <vector>

#include "recognition/local/kmeans.hpp"

namespace kinsim::recognition {

class ClusterClassifier {
 public:
  /// `labels` are class indices 0..classes-1, one per row.
  static ClusterClassifier train(const FeatureRows& rows, const std::vector<int>& labels,
                                 int classes, const KMeansOptions& options = {});

  int predict(const float* row) const;
  std::vector<int> predict(const FeatureRows& rows, int threads = 0) const;

  const KMeans& kmeans() const { return kmeans_; }
  /// The class of each cluster (-1: empty).
  const std::vector<int>& cluster_classes() const { return cluster_class_; }

 private:
  KMeans kmeans_;
  std::vector<int> cluster_class_;
};

}  // namespace kinsim::recognition
