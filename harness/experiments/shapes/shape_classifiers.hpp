#pragma once
/// The two per-point shape classifiers of `kinsim experiment shapes`, trained on rendered
/// samples: Bedkowski's k-means on PFH with clusters named by majority, and the stronger RBF
/// SVM on PFH + FPFH + curvature. The online system uses the SVM.

#include <cstdint>
#include <vector>

#include "harness/experiments/shapes/shape_coverage.hpp"
#include "harness/experiments/shapes/shape_samples.hpp"
#include "recognition/local/cluster_classifier.hpp"
#include "recognition/svm/svm_classifier.hpp"

namespace kinsim::harness {

struct ShapeTrainingOptions {
  /// Training rows kept per class (evenly spread): planes are plentiful (every plate and cap
  /// shows them), and libsvm's training time grows with the square of the rows.
  int rows_per_class = 400;
  /// Cross-validated grid of the SVM (features scaled to [0, 1]; 166 dimensions put the
  /// usual 1 / dims gamma at 2^-7; the grid reaches 2^-1 for the multi-scale values).
  std::vector<double> log2_c{3, 6, 9};
  std::vector<double> log2_gamma{-7, -5, -3, -1};
  int folds = 3;
  /// k of the k-means: chosen from these by cross-validation over the training instances.
  std::vector<int> cluster_counts{14, 28, 56, 112};
  std::uint64_t seed = 1;
  int threads = 0;
};

/// The same samples with at most `per_class` rows of each label, evenly spread.
ShapeSamples balance_classes(const ShapeSamples& samples, int classes, int per_class);

recognition::SvmClassifier train_shape_svm(const ShapeSamples& train,
                                           const ShapeTrainingOptions& options);
/// One k's cross-validated accuracy (folds: training instances, so no instance is in both).
struct ClusterCountScore {
  int k = 0;
  double accuracy = 0;
};

/// k-means on the PFH columns of the combined features, k chosen by 3-fold cross-validation
/// over the training instances (ties: the smaller k); `scores` receives every k's figure.
recognition::ClusterClassifier train_shape_clusters(
    const ShapeSamples& train, const ShapeTrainingOptions& options,
    std::vector<ClusterCountScore>* scores = nullptr);

/// Instances of every class, seeds first_seed.., each seen from the given views.
std::vector<ShapeInstanceViews> shape_instances(int per_class, std::uint64_t first_seed,
                                                const std::vector<double>& azimuths_deg,
                                                const std::vector<double>& distances,
                                                std::uint64_t noise_seed);

/// Instances of every class with covering_shape_seeds(class, per_class, first_seed, pool),
/// each seen from the given views.
std::vector<ShapeInstanceViews> covering_shape_instances(int per_class, std::uint64_t first_seed,
                                                         int pool,
                                                         const std::vector<double>& azimuths_deg,
                                                         const std::vector<double>& distances,
                                                         std::uint64_t noise_seed);

/// The classifier the online system and the demo use: the instances and views `kinsim
/// experiment shapes` trains on (the 10 covering instances of every class out of seeds 1..100,
/// azimuths -30/0/30, 1.0-2.0 m, 600 rows per class; its own noise seed) seen by `sensor` (the
/// features at VGA differ from QVGA's: more, noisier neighbours), with the C = 2^3, gamma = 2^-1
/// the experiment's cross-validation chooses on them, without repeating the search. `quick` (the
/// demo): seeds 1-2 of each class, two views each, 150 rows per class, C = 2^3, gamma = 2^-3.
recognition::SvmClassifier train_online_classifier(
    const recognition::OnlinePipelineOptions& o, int threads, bool quick = false,
    const SensorModel& sensor = SensorModel::kinect_qvga());

}  // namespace kinsim::harness
