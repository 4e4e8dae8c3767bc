#include <gtest/gtest.h>

#include <random>

#include "recognition/local/cluster_classifier.hpp"
#include "recognition/local/kmeans.hpp"
#include "recognition/online/online_pipeline.hpp"

namespace kinsim::recognition {
namespace {

/// Three well separated Gaussian blobs in 4 dimensions, 60 rows each, blob index as label.
FeatureRows blobs(std::vector<int>* labels) {
  std::mt19937 rng(5);
  std::normal_distribution<float> g(0.0f, 0.1f);
  const float centres[3][4] = {{0, 0, 0, 0}, {5, 5, 0, 0}, {0, 5, 5, 5}};
  FeatureRows rows(4);
  for (int i = 0; i < 180; ++i) {
    const int c = i % 3;
    float r[4];
    for (int d = 0; d < 4; ++d) r[d] = centres[c][d] + g(rng);
    rows.push_back(r, r + 4);
    labels->push_back(c);
  }
  return rows;
}

TEST(KMeans, FindsSeparatedBlobs) {
  std::vector<int> labels;
  const FeatureRows rows = blobs(&labels);
  KMeansOptions o;
  o.k = 3;
  const KMeans km = KMeans::fit(rows, o);
  const std::vector<int> a = km.assign(rows);
  // Every blob in one cluster, the three clusters distinct.
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], a[std::size_t(labels[i])]);
  EXPECT_NE(a[0], a[1]);
  EXPECT_NE(a[1], a[2]);
  EXPECT_NE(a[0], a[2]);
  // Each centroid within the blob's spread of its centre.
  EXPECT_NEAR(km.centroids().row(std::size_t(a[1]))[0], 5.0f, 0.1f);
  EXPECT_LT(km.inertia(), 180 * 4 * 0.02);
}

TEST(KMeans, SameResultForAnyThreadCount) {
  std::vector<int> labels;
  const FeatureRows rows = blobs(&labels);
  KMeansOptions o;
  o.k = 7;  // more clusters than blobs: the split depends on the seeded start
  o.seed = 3;
  o.threads = 1;
  const KMeans one = KMeans::fit(rows, o);
  o.threads = 2;
  const KMeans two = KMeans::fit(rows, o);
  EXPECT_EQ(one.centroids().values, two.centroids().values);
  EXPECT_EQ(one.iterations(), two.iterations());
}

TEST(KMeans, RejectsTooFewRows) {
  FeatureRows rows(2);
  rows.values = {1.0f, 2.0f};
  KMeansOptions o;
  o.k = 2;
  EXPECT_THROW(KMeans::fit(rows, o), std::invalid_argument);
}

TEST(ClusterClassifier, NamesClustersByMajority) {
  std::vector<int> labels;
  const FeatureRows rows = blobs(&labels);
  // Blob 2 carries label 1 in most rows, label 0 in a few: its cluster must answer 1.
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == 2) labels[i] = i % 15 == 2 ? 0 : 1;
  KMeansOptions o;
  o.k = 3;
  const ClusterClassifier c = ClusterClassifier::train(rows, labels, 3, o);
  EXPECT_EQ(c.predict(rows.row(0)), 0);
  EXPECT_EQ(c.predict(rows.row(1)), 1);
  EXPECT_EQ(c.predict(rows.row(2)), 1);
}

TEST(SpreadSample, TakesTheMiddleOfEqualSlices) {
  std::vector<int> v(100);
  for (int i = 0; i < 100; ++i) v[std::size_t(i)] = i;
  EXPECT_EQ(spread_sample(v, 4), (std::vector<int>{12, 37, 62, 87}));
  EXPECT_EQ(spread_sample({1, 2}, 64), (std::vector<int>{1, 2}));
  EXPECT_TRUE(spread_sample(v, 0).empty());
}

}  // namespace
}  // namespace kinsim::recognition
