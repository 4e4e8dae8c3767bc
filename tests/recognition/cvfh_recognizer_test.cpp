#include "recognition/cvfh/cvfh_recognizer.hpp"

#include <random>

#include <gtest/gtest.h>

#include "recognition/cvfh/cluster_cvfh.hpp"

namespace kinsim::recognition {
namespace {

core::VfhSignature random_signature(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 10.0f);
  core::VfhSignature s;
  for (float& b : s) b = u(rng);
  return s;
}

TEST(CvfhRecognizer, KdTreeFindsTheBruteForceNearestView) {
  std::mt19937 rng(5);
  std::vector<CvfhView> views;
  for (int v = 0; v < 60; ++v) {
    CvfhView view;
    view.label = v % 3 == 0 ? "mug" : v % 3 == 1 ? "can" : "box";
    for (int k = 0; k < 1 + v % 3; ++k) view.signatures.push_back(random_signature(rng));
    views.push_back(view);
  }
  CvfhRecognizer r;
  r.train(views);
  for (int q = 0; q < 30; ++q) {
    const std::vector<core::VfhSignature> query = {random_signature(rng), random_signature(rng)};
    double best = 1e300;
    int best_view = -1;
    for (std::size_t v = 0; v < views.size(); ++v)
      for (const auto& s : views[v].signatures)
        for (const auto& x : query)
          if (l1_distance(x, s) < best) best = l1_distance(x, s), best_view = int(v);
    const CvfhMatch m = r.match(query);
    EXPECT_EQ(m.view, best_view);
    EXPECT_DOUBLE_EQ(m.distance, best);
    EXPECT_EQ(m.label, views[std::size_t(best_view)].label);
    EXPECT_TRUE(m.accepted);
  }
}

TEST(CvfhRecognizer, RejectsMatchesBeyondTheDistance) {
  std::mt19937 rng(9);
  CvfhView view;
  view.label = "bowl";
  view.signatures = {random_signature(rng)};
  CvfhRecognizer r;
  r.train({view});
  core::VfhSignature near = view.signatures[0];
  near[0] += 1.0f;
  r.set_reject_distance(1.5);
  EXPECT_EQ(r.match({near}).label, "bowl");
  near[1] += 1.0f;
  const CvfhMatch far = r.match({near});
  EXPECT_FALSE(far.accepted);
  EXPECT_EQ(far.label, "unknown");
  EXPECT_EQ(far.view, 0);
  r.set_reject_distance("bowl", 2.5);  // the class's own distance wins over the common one
  EXPECT_TRUE(r.match({near}).accepted);
  EXPECT_EQ(r.reject_distance("mug"), 1.5);
  EXPECT_EQ(r.match({}).view, -1);
  EXPECT_THROW(CvfhRecognizer().train({}), std::invalid_argument);
}

TEST(ClusterCvfh, PlaneClusterHasOneSmoothRegion) {
  // A 40 x 40 patch of a plane 1 m in front of the sensor, 4 mm apart, in an organized frame.
  core::OrganizedCloud c;
  c.width = 60, c.height = 60;
  c.intrinsics = {250, 250, 29.5, 29.5};
  std::vector<std::uint32_t> cluster;
  for (int v = 0; v < 60; ++v)
    for (int u = 0; u < 60; ++u) {
      c.points.emplace_back(0.004f * float(u - 30), 0.004f * float(v - 30), 1.0f);
      if (u >= 10 && u < 50 && v >= 10 && v < 50) cluster.push_back(std::uint32_t(v * 60 + u));
    }
  const std::vector<core::VfhSignature> s = cluster_cvfh(c, cluster);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(cluster_cvfh(c, {0, 1}).empty());
}

}  // namespace
}  // namespace kinsim::recognition
