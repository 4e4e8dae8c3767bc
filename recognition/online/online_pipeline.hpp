#pragma once
/// Bedkowski's online moving-shape system on a static sensor's frames: normals → motion
/// region → up to 64 descriptors in the region → per-point shape classes → the object's class
/// by majority vote. One object per frame: the largest moving region.

#include <string>
#include <vector>

#include "core/cloud/organized_cloud.hpp"
#include "core/motion/motion_detection.hpp"
#include "core/normals/normal_estimation.hpp"
#include "recognition/local/point_features.hpp"
#include "recognition/svm/svm_classifier.hpp"

namespace kinsim::recognition {

struct OnlinePipelineOptions {
  core::NormalOptions normals;  ///< fast (integral-image) normals, border filled
  core::MotionOptions motion;
  PointFeatureOptions features;
  int max_signatures = 64;  ///< Bedkowski's budget of PFH per frame
  int threads = 0;          ///< every stage; 0: all cores
};

/// Wall time of each perception stage of the last frame, ms.
struct OnlineStageTimes {
  double normals = 0, motion = 0, features = 0, classify = 0;
  double total() const { return normals + motion + features + classify; }
};

struct OnlineDetection {
  bool found = false;             ///< a moving region held at least one classifiable point
  core::MotionRegion region;      ///< the largest moving region (pixels, bounding box)
  std::vector<int> sampled;       ///< pixel indices the descriptors were computed at
  std::vector<int> point_labels;  ///< per sampled point: class index
  std::vector<int> votes;         ///< per class: points voting for it
  int label = -1;                 ///< the majority class (ties: lower index); -1 when not found
  double share = 0;               ///< votes of the winner / points classified
};

class OnlinePipeline {
 public:
  /// `classifier` labels rows of options.features' kind with 0..classes-1; it must outlive
  /// the pipeline.
  OnlinePipeline(const SvmClassifier& classifier, int classes, OnlinePipelineOptions options);

  /// Processes the next frame. The first frame only primes the motion reference (found =
  /// false). Frames must come from the same static sensor and have the same size.
  const OnlineDetection& process(const core::OrganizedCloud& cloud);

  const OnlineDetection& detection() const { return detection_; }
  const OnlineStageTimes& times() const { return times_; }
  const core::MotionResult& motion() const { return motion_; }
  const core::NormalCloud& normals() const { return normals_[current_]; }
  const OnlinePipelineOptions& options() const { return options_; }

 private:
  void classify_region(const core::OrganizedCloud& cloud);

  const SvmClassifier& classifier_;
  int classes_;
  OnlinePipelineOptions options_;
  core::MotionDetector detector_;
  core::OrganizedCloud previous_;
  core::NormalCloud normals_[2];
  int current_ = 0;
  bool primed_ = false;
  core::MotionResult motion_;
  OnlineDetection detection_;
  OnlineStageTimes times_;
};

/// Up to `budget` of `candidates`, evenly spread over them in their order (all when fewer).
std::vector<int> spread_sample(const std::vector<int>& candidates, int budget);

}  // namespace kinsim::recognition
