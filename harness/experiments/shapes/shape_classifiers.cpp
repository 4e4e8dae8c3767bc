#include "harness/experiments/shapes/shape_classifiers.hpp"

#include "harness/experiments/shapes/shape_truth.hpp"

namespace kinsim::harness {

ShapeSamples balance_classes(const ShapeSamples& samples, int classes, int per_class) {
  std::vector<std::vector<int>> rows(static_cast<std::size_t>(classes));
  for (std::size_t r = 0; r < samples.labels.size(); ++r)
    rows[std::size_t(samples.labels[r])].push_back(int(r));
  std::vector<int> keep;
  for (const auto& c : rows)
    for (int r : recognition::spread_sample(c, per_class)) keep.push_back(r);
  std::sort(keep.begin(), keep.end());
  ShapeSamples out;
  out.features = recognition::FeatureRows(samples.features.dims);
  out.views = samples.views;
  for (int r : keep) {
    out.features.push_back(samples.features.row(std::size_t(r)),
                           samples.features.row(std::size_t(r)) + samples.features.dims);
    out.labels.push_back(samples.labels[std::size_t(r)]);
    out.instance.push_back(samples.instance[std::size_t(r)]);
  }
  return out;
}

recognition::SvmClassifier train_shape_svm(const ShapeSamples& train,
                                           const ShapeTrainingOptions& options) {
  recognition::SvmTrainingOptions svm;
  svm.log2_c = options.log2_c;
  svm.log2_gamma = options.log2_gamma;
  svm.folds = options.folds;
  svm.seed = options.seed;
  svm.threads = options.threads;
  return recognition::SvmClassifier::train(train.features, train.labels, svm);
}

recognition::ClusterClassifier train_shape_clusters(const ShapeSamples& train,
                                                    const ShapeTrainingOptions& options,
                                                    std::vector<ClusterCountScore>* scores) {
  const recognition::FeatureRows pfh =
      feature_columns(train.features, 0, std::tuple_size<core::PfhSignature>::value);
  const int classes = int(shape_class_names().size());
  recognition::KMeansOptions km;
  km.seed = options.seed;
  km.threads = options.threads;
  constexpr int kFolds = 3;
  int best_k = options.cluster_counts.front();
  double best = -1;
  for (int k : options.cluster_counts) {
    std::size_t hits = 0, total = 0;
    for (int f = 0; f < kFolds; ++f) {
      recognition::FeatureRows fit_rows(pfh.dims), held_rows(pfh.dims);
      std::vector<int> fit_labels, held_labels;
      for (std::size_t r = 0; r < pfh.rows(); ++r) {
        const bool held = train.instance[r] % kFolds == f;
        (held ? held_rows : fit_rows).push_back(pfh.row(r), pfh.row(r) + pfh.dims);
        (held ? held_labels : fit_labels).push_back(train.labels[r]);
      }
      if (held_rows.rows() == 0 || fit_rows.rows() < std::size_t(k)) continue;
      km.k = k;
      const auto c = recognition::ClusterClassifier::train(fit_rows, fit_labels, classes, km);
      const std::vector<int> predicted = c.predict(held_rows, options.threads);
      for (std::size_t r = 0; r < predicted.size(); ++r) hits += predicted[r] == held_labels[r];
      total += predicted.size();
    }
    const double accuracy = total ? double(hits) / double(total) : 0.0;
    if (scores) scores->push_back({k, accuracy});
    if (accuracy > best) best = accuracy, best_k = k;
  }
  km.k = best_k;
  return recognition::ClusterClassifier::train(pfh, train.labels, classes, km);
}

std::vector<ShapeInstanceViews> shape_instances(int per_class, std::uint64_t first_seed,
                                                const std::vector<double>& azimuths_deg,
                                                const std::vector<double>& distances,
                                                std::uint64_t noise_seed) {
  std::vector<ShapeInstanceViews> out;
  for (std::size_t c = 0; c < shape_class_names().size(); ++c)
    for (int i = 0; i < per_class; ++i) {
      ShapeInstanceViews v;
      v.shape = static_cast<procedural::ShapeClass>(c);
      v.seed = first_seed + std::uint64_t(i);
      v.azimuths_deg = azimuths_deg;
      v.distances = distances;
      v.noise_seed = noise_seed * 1000003ull + c * 1009ull + v.seed;
      out.push_back(v);
    }
  return out;
}

std::vector<ShapeInstanceViews> covering_shape_instances(int per_class, std::uint64_t first_seed,
                                                         int pool,
                                                         const std::vector<double>& azimuths_deg,
                                                         const std::vector<double>& distances,
                                                         std::uint64_t noise_seed) {
  std::vector<ShapeInstanceViews> out;
  for (std::size_t c = 0; c < shape_class_names().size(); ++c) {
    const auto shape = static_cast<procedural::ShapeClass>(c);
    for (std::uint64_t seed : covering_shape_seeds(shape, per_class, first_seed, pool)) {
      ShapeInstanceViews v;
      v.shape = shape;
      v.seed = seed;
      v.azimuths_deg = azimuths_deg;
      v.distances = distances;
      v.noise_seed = noise_seed * 1000003ull + c * 1009ull + v.seed;
      out.push_back(v);
    }
  }
  return out;
}

recognition::SvmClassifier train_online_classifier(const recognition::OnlinePipelineOptions& o,
                                                   int threads, bool quick,
                                                   const SensorModel& sensor) {
  ShapeSampleOptions sample_options;
  sample_options.sensor = sensor;
  sample_options.perception = o;
  sample_options.threads = threads;
  const ShapeSamples samples =
      quick ? render_shape_samples(shape_instances(2, 1, {-20, 20}, {1.3, 1.8}, 77), sample_options)
            : render_shape_samples(
                  covering_shape_instances(10, 1, 100, {-30, 0, 30}, {1.0, 1.5, 2.0}, 77),
                  sample_options);
  ShapeTrainingOptions t;
  t.log2_c = {3};
  t.log2_gamma = {quick ? -3.0 : -1.0};
  t.threads = threads;
  return train_shape_svm(
      balance_classes(samples, int(shape_class_names().size()), quick ? 150 : 600), t);
}

}  // namespace kinsim::harness
