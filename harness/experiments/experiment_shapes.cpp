/// kinsim experiment shapes: per-point primitive shape classes on noisy rendered views
/// (Bedkowski §4.2 reports 60-70% with PFH + k-means). Train on some instances (sizes and
/// proportions), views and noise seeds, test on other instances seen from other azimuths and
/// distances with other noise; per-class accuracy of the k-means classes and of the SVM.

#include <cmath>
#include <cstdio>

#include "common/stopwatch.hpp"
#include "harness/experiments/experiment.hpp"
#include "harness/experiments/shapes/shape_classifiers.hpp"
#include "harness/experiments/shapes/shape_truth.hpp"
#include "recognition/evaluation/confusion_matrix.hpp"

namespace kinsim::harness {

namespace {

constexpr int kTrainPool = 100;  ///< seeds 1-100 train, 101.. test

recognition::ConfusionMatrix evaluate(const ShapeSamples& test, const std::vector<int>& predicted) {
  recognition::ConfusionMatrix m(shape_class_names());
  for (std::size_t r = 0; r < test.labels.size(); ++r) m.add(test.labels[r], predicted[r]);
  return m;
}

double min_class_accuracy(const recognition::ConfusionMatrix& m) {
  double lowest = 1.0;
  for (int c = 0; c < int(m.classes().size()); ++c)
    if (m.total(c) > 0) lowest = std::min(lowest, m.class_accuracy(c));
  return lowest;
}

}  // namespace

ExperimentResult run_shapes_experiment(const ExperimentOptions& o) {
  Stopwatch clock;
  const int classes = int(shape_class_names().size());
  // Train: seeds from 1-100, azimuths -30/0/30, distances 1.0-2.0 m. Test: seeds 101.., azimuths
  // -15/15 (and 45 with --full), distances between the training ones, other noise seeds.
  const int train_per_class = o.full ? 16 : 10, test_per_class = o.full ? 6 : 3;
  const std::vector<double> train_az{-30, 0, 30}, train_d{1.0, 1.5, 2.0};
  const std::vector<double> test_az =
      o.full ? std::vector<double>{-45, -15, 15, 45} : std::vector<double>{-15, 15};
  const std::vector<double> test_d =
      o.full ? std::vector<double>{1.25, 1.75, 2.25} : std::vector<double>{1.25, 1.75};
  ShapeSampleOptions sample_options;
  sample_options.perception = default_online_options(o.threads);
  sample_options.threads = o.threads;
  // Training instances: those of seeds 1-100 that span each generator's sizes and proportions
  // (covering_shape_seeds); test instances: the next seeds as drawn, so every test instance
  // comes from the distribution the training set covers.
  const auto train_instances =
      covering_shape_instances(train_per_class, 1, kTrainPool, train_az, train_d, o.seed);
  const auto test_instances = shape_instances(test_per_class, 101, test_az, test_d, o.seed + 500);
  const ShapeSamples train_all = render_shape_samples(train_instances, sample_options);
  const ShapeSamples test = render_shape_samples(test_instances, sample_options);
  if (o.progress)
    std::fprintf(stderr,
                 "shapes: %d training views (%zu points), %d test views (%zu points), "
                 "%.1f s\n",
                 train_all.views, train_all.labels.size(), test.views, test.labels.size(),
                 clock.seconds());
  ShapeTrainingOptions training;
  training.rows_per_class = o.full ? 1200 : 600;
  training.seed = o.seed;
  training.threads = o.threads;
  const ShapeSamples train = balance_classes(train_all, classes, training.rows_per_class);
  const recognition::SvmClassifier svm = train_shape_svm(train, training);
  std::vector<ClusterCountScore> k_scores;
  const recognition::ClusterClassifier clusters = train_shape_clusters(train, training, &k_scores);
  nlohmann::json k_cv = nlohmann::json::object();
  for (const ClusterCountScore& s : k_scores) k_cv[std::to_string(s.k)] = s.accuracy;
  if (o.progress)
    std::fprintf(stderr, "shapes: trained on %zu rows (C 2^%g, gamma 2^%g), %.1f s\n",
                 train.labels.size(), std::log2(svm.parameters().c),
                 std::log2(svm.parameters().gamma), clock.seconds());

  std::vector<int> svm_labels;
  for (const auto& p : svm.predict(test.features, o.threads)) svm_labels.push_back(p.label);
  const recognition::FeatureRows test_pfh =
      feature_columns(test.features, 0, std::tuple_size<core::PfhSignature>::value);
  const std::vector<int> kmeans_labels = clusters.predict(test_pfh, o.threads);
  const recognition::ConfusionMatrix svm_m = evaluate(test, svm_labels);
  const recognition::ConfusionMatrix km_m = evaluate(test, kmeans_labels);

  nlohmann::json train_seeds = nlohmann::json::object();
  for (const ShapeInstanceViews& v : train_instances)
    train_seeds[procedural::shape_class_name(v.shape)].push_back(v.seed);
  ExperimentResult r;
  r.metrics["per_class_accuracy"] = svm_m.per_class_accuracy_json();
  r.metrics["min_class_accuracy"] = min_class_accuracy(svm_m);
  r.metrics["accuracy"] = svm_m.accuracy();
  r.metrics["kmeans_per_class_accuracy"] = km_m.per_class_accuracy_json();
  r.metrics["kmeans_accuracy"] = km_m.accuracy();
  r.targets["min_class_accuracy"] = 0.9;
  r.met = min_class_accuracy(svm_m) >= 0.9;
  const auto& cv = svm.cross_validation();
  r.details = {
      {"features", recognition::point_feature_name(sample_options.perception.features.kind)},
      {"radius_m", sample_options.perception.features.radius},
      {"sensor", sample_options.sensor.name},
      {"train",
       {{"instances_per_class", train_per_class},
        {"seed_pool", {1, kTrainPool}},
        {"seeds", train_seeds},
        {"azimuths_deg", train_az},
        {"distances_m", train_d},
        {"views", train_all.views},
        {"rows", train.labels.size()}}},
      {"test",
       {{"instances_per_class", test_per_class},
        {"first_seed", 101},
        {"azimuths_deg", test_az},
        {"distances_m", test_d},
        {"views", test.views},
        {"rows", test.labels.size()}}},
      {"svm",
       {{"log2_c", std::log2(svm.parameters().c)},
        {"log2_gamma", std::log2(svm.parameters().gamma)},
        {"cv_accuracy", cv.best_accuracy},
        {"support_vectors", svm.support_vectors()},
        {"confusion", svm_m.to_json()}}},
      {"kmeans",
       {{"k", clusters.kmeans().k()},
        {"k_cv_accuracy", k_cv},
        {"iterations", clusters.kmeans().iterations()},
        {"cluster_classes", clusters.cluster_classes()},
        {"confusion", km_m.to_json()}}}};
  char line[256];
  r.markdown = std::string(
                   "Per-point classes on noisy QVGA views of unseen instances (ground "
                   "truth: harness/shape_truth.hpp).\n\n| class | SVM (") +
               recognition::point_feature_name(sample_options.perception.features.kind) +
               ") | k-means on PFH (k = " + std::to_string(clusters.kmeans().k()) +
               ") |\n|---|---|---|\n";
  for (int c = 0; c < classes; ++c) {
    std::snprintf(line, sizeof line, "| %s | %.1f%% | %.1f%% |\n",
                  shape_class_names()[std::size_t(c)].c_str(), 100 * svm_m.class_accuracy(c),
                  100 * km_m.class_accuracy(c));
    r.markdown += line;
  }
  std::snprintf(line, sizeof line,
                "| all points | %.1f%% | %.1f%% |\n\nBedkowski et al. report 60-70%% for PFH + "
                "k-means; target >= 90%% per class for the stronger classifier.\n\n",
                100 * svm_m.accuracy(), 100 * km_m.accuracy());
  r.markdown += line;
  r.markdown += "### SVM confusion (rows: truth)\n\n" + svm_m.to_markdown() +
                "\n### k-means confusion (rows: truth)\n\n" + km_m.to_markdown();
  return r;
}

}  // namespace kinsim::harness
