#pragma once
/// `kinsim train`, `classify` and `recognize`: the VFH recognizers trained on a dataset spec and
/// asked about clouds. Each run checks its options first and throws UsageError for bad input.

#include <string>
#include <vector>

namespace kinsim::harness {

/// `kinsim train SPEC --out MODEL`: the SVM and chi-square nearest-view recognizers.
struct TrainOptions {
  std::string spec, out, data;
  std::vector<std::string> splits;
  int threads = 0, folds = 5;
  double novelty_quantile = 0.99;  ///< recognition/global/novelty_gate.hpp
};
void run_train(const TrainOptions& options);

/// `kinsim classify MODEL CLOUD.pcd`: the class of an object cloud, or of each object of a frame.
struct ClassifyOptions {
  std::string model, cloud;
  int threads = 0;
  int min_cluster = 200;
};
void run_classify(const ClassifyOptions& options);

/// `kinsim recognize MODEL CLOUD.pcd`: the nearest training views of a segmented object cloud.
struct RecognizeOptions {
  std::string model, cloud;
  int k = 5;
  int threads = 0;
  bool nearest_distance = false;
  std::vector<double> camera_pose;  ///< x y z qw qx qy qz: the optical frame in the world
  int rerank = 0;
  float extent_weight = 0;
  bool extent_no_width = false;
  float profile_share_weight = 0, profile_width_weight = 0;
};
void run_recognize(const RecognizeOptions& options);

}  // namespace kinsim::harness
