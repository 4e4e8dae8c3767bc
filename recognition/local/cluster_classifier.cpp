#include "recognition/local/cluster_classifier.hpp"

#include <stdexcept>

namespace kinsim::recognition {

ClusterClassifier ClusterClassifier::train(const FeatureRows& rows, const std::vector<int>& labels,
                                           int classes, const KMeansOptions& options) {
  if (labels.size() != rows.rows())
    throw std::invalid_argument("cluster classifier: one label per row expected");
  ClusterClassifier out;
  out.kmeans_ = KMeans::fit(rows, options);
  const std::vector<int> cluster = out.kmeans_.assign(rows, options.threads);
  std::vector<std::size_t> votes(std::size_t(options.k) * std::size_t(classes), 0);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0 || labels[i] >= classes)
      throw std::invalid_argument("cluster classifier: label out of range");
    ++votes[std::size_t(cluster[i]) * std::size_t(classes) + std::size_t(labels[i])];
  }
  out.cluster_class_.assign(std::size_t(options.k), -1);
  for (int c = 0; c < options.k; ++c) {
    std::size_t best = 0;
    for (int l = 0; l < classes; ++l) {
      const std::size_t v = votes[std::size_t(c) * std::size_t(classes) + std::size_t(l)];
      if (v > best) best = v, out.cluster_class_[std::size_t(c)] = l;
    }
  }
  return out;
}

int ClusterClassifier::predict(const float* row) const {
  return cluster_class_[std::size_t(kmeans_.nearest(row))];
}

std::vector<int> ClusterClassifier::predict(const FeatureRows& rows, int threads) const {
  std::vector<int> out = kmeans_.assign(rows, threads);
  for (int& c : out) c = cluster_class_[std::size_t(c)];
  return out;
}

}  // namespace kinsim::recognition
