/// The comparison rules of golden cases (harness/golden/golden_compare.cpp, in kinsim::harness):
/// exact and tolerant numbers, the first difference named by path, hashes after summaries,
/// experiments without their timings.

#include <gtest/gtest.h>

#include "harness/golden/golden_compare.hpp"

namespace {

using kinsim::harness::exact_rule;
using kinsim::harness::experiment_difference;
using kinsim::harness::first_difference;
using kinsim::harness::hashed_difference;
using kinsim::harness::tolerance_rule;
using nlohmann::json;

TEST(GoldenCompare, ExactNamesTheFirstDifferingPath) {
  const json g = {{"a", {{"b", json::array({1, 2, 3})}}}, {"c", "x"}};
  json n = g;
  EXPECT_FALSE(first_difference(g, n, exact_rule()));
  n["a"]["b"][1] = 5;
  const auto d = first_difference(g, n, exact_rule());
  ASSERT_TRUE(d);
  EXPECT_EQ(d->path, "a.b[1]");
  EXPECT_EQ(d->what, "a.b[1]: golden 2, now 5");
  n = g;
  n["a"]["b"].push_back(4);
  EXPECT_EQ(first_difference(g, n, exact_rule())->path, "a.b");
  n = g;
  n["new"] = 1;
  EXPECT_EQ(first_difference(g, n, exact_rule())->path, "new");
  n = g;
  n["golden"] = {{"command", "anything"}};  // provenance is never compared
  EXPECT_FALSE(first_difference(g, n, exact_rule()));
}

TEST(GoldenCompare, ToleranceIsRelativeOrAbsoluteWhicheverIsLarger) {
  const json g = {{"x", 100.0}, {"z", 0.0}};
  EXPECT_FALSE(first_difference(g, {{"x", 100.9}, {"z", 0.0}}, tolerance_rule({0.01, 1e-9})));
  EXPECT_TRUE(first_difference(g, {{"x", 101.1}, {"z", 0.0}}, tolerance_rule({0.01, 1e-9})));
  EXPECT_TRUE(first_difference(g, {{"x", 100.0}, {"z", 1e-6}}, tolerance_rule({0.01, 1e-9})));
  EXPECT_FALSE(first_difference(g, {{"x", 100.0}, {"z", 1e-6}}, tolerance_rule({0.01, 1e-5})));
  EXPECT_TRUE(first_difference({{"s", "a"}}, {{"s", "b"}}, tolerance_rule({1.0, 1.0})));
}

TEST(GoldenCompare, SummariesAreReportedBeforeHashes) {
  const json g = {{"out", {{"mean", 1.0}, {"sha256", "aaaa"}}}};
  auto d = hashed_difference(g, {{"out", {{"mean", 1.5}, {"sha256", "bbbb"}}}}, {1e-5, 0});
  ASSERT_TRUE(d);
  EXPECT_EQ(d->path, "out.mean");
  d = hashed_difference(g, {{"out", {{"mean", 1.0}, {"sha256", "bbbb"}}}}, {1e-5, 0});
  ASSERT_TRUE(d);
  EXPECT_EQ(d->path, "out.sha256");
  // Within the summary tolerance but with another hash: still a failure.
  EXPECT_TRUE(
      hashed_difference(g, {{"out", {{"mean", 1.0 + 1e-9}, {"sha256", "aaaa"}}}}, {1e-5, 0}));
}

TEST(GoldenCompare, ExperimentsCompareAccuraciesNotTimings) {
  const json g = {
      {"experiment", "caran"},
      {"metrics", {{"per_class_accuracy", {{"chair", 0.97}, {"table", 0.95}}}, {"fps_qvga", 40.0}}},
      {"targets", {{"per_class_accuracy", 0.95}}},
      {"met", true}};
  json n = g;
  n["metrics"]["fps_qvga"] = 12.0;
  n["metrics"]["per_class_accuracy"]["chair"] = 0.965;
  EXPECT_FALSE(experiment_difference(g, n, 0.01));
  n["metrics"]["per_class_accuracy"]["table"] = 0.93;
  auto d = experiment_difference(g, n, 0.01);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->path, "metrics.per_class_accuracy.table");
  n = g;
  n["met"] = false;
  d = experiment_difference(g, n, 0.01);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->path, "met");
}

}  // namespace
