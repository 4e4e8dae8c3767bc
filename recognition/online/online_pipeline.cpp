#include "recognition/online/online_pipeline.hpp"

#include "common/stopwatch.hpp"
#include "core/motion/motion_normals.hpp"
#include "core/search/organized_search.hpp"

namespace kinsim::recognition {

std::vector<int> spread_sample(const std::vector<int>& candidates, int budget) {
  const std::size_t n = candidates.size(), b = std::size_t(std::max(0, budget));
  if (n <= b) return candidates;
  std::vector<int> out;
  out.reserve(b);
  // The middle of each of b equal slices: deterministic and spread over the whole region.
  for (std::size_t k = 0; k < b; ++k) out.push_back(candidates[(2 * k + 1) * n / (2 * b)]);
  return out;
}

OnlinePipeline::OnlinePipeline(const SvmClassifier& classifier, int classes,
                               OnlinePipelineOptions options)
    : classifier_(classifier), classes_(classes), options_(options) {
  options_.normals.threads = options_.threads;
  options_.motion.threads = options_.threads;
  options_.features.threads = options_.threads;
  detector_ = core::MotionDetector(options_.motion);
}

const OnlineDetection& OnlinePipeline::process(const core::OrganizedCloud& cloud) {
  times_ = {};
  detection_ = {};
  const int next = primed_ ? 1 - current_ : current_;
  Stopwatch sw;
  normals_[next] = core::estimate_motion_normals(cloud, options_.normals);
  times_.normals = sw.millis();
  if (primed_) {
    sw.restart();
    detector_.detect(previous_, normals_[current_], cloud, normals_[next], motion_);
    times_.motion = sw.millis();
    current_ = next;
    classify_region(cloud);
  }
  current_ = next;
  primed_ = true;
  previous_.width = cloud.width;
  previous_.height = cloud.height;
  previous_.intrinsics = cloud.intrinsics;
  previous_.viewpoint = cloud.viewpoint;
  previous_.points = cloud.points;
  return detection_;
}

void OnlinePipeline::classify_region(const core::OrganizedCloud& cloud) {
  if (motion_.regions.empty()) return;
  std::size_t best = 0;
  for (std::size_t r = 1; r < motion_.regions.size(); ++r)
    if (motion_.regions[r].points > motion_.regions[best].points) best = r;
  const core::MotionRegion& region = motion_.regions[best];
  detection_.region = region;
  // The region's moving points (where the object is now) with a normal to describe them.
  const core::NormalCloud& n = normals_[current_];
  std::vector<int> candidates;
  for (int pixel : motion_.moving_indices) {
    const int u = pixel % cloud.width, v = pixel / cloud.width;
    if (u < region.u_min || u > region.u_max || v < region.v_min || v > region.v_max) continue;
    if (n.normals[std::size_t(pixel)].allFinite()) candidates.push_back(pixel);
  }
  detection_.sampled = spread_sample(candidates, options_.max_signatures);
  if (detection_.sampled.empty()) return;
  Stopwatch sw;
  const core::OrganizedWindowSearch search(cloud);
  const core::DescriptorInput in{cloud.points, n.normals, search};
  const FeatureRows rows = point_features(in, n.curvature, detection_.sampled, options_.features);
  times_.features = sw.millis();
  sw.restart();
  const std::vector<SvmPrediction> predictions = classifier_.predict(rows, options_.threads);
  detection_.votes.assign(std::size_t(classes_), 0);
  for (const SvmPrediction& p : predictions) {
    detection_.point_labels.push_back(p.label);
    if (p.label >= 0 && p.label < classes_) ++detection_.votes[std::size_t(p.label)];
  }
  int winner = 0;
  for (int c = 1; c < classes_; ++c)
    if (detection_.votes[std::size_t(c)] > detection_.votes[std::size_t(winner)]) winner = c;
  detection_.label = winner;
  detection_.share = double(detection_.votes[std::size_t(winner)]) / double(predictions.size());
  detection_.found = true;
  times_.classify = sw.millis();
}

}  // namespace kinsim::recognition
