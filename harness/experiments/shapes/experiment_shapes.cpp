/// kinsim experiment shapes: per-point primitive shape classes on noisy rendered views
/// (Bedkowski §4.2 reports 60-70% with PFH + k-means). Train on some instances (sizes and
/// proportions), views and noise seeds, test on other instances seen from other azimuths and
/// distances with other noise; per-class accuracy of the k-means classes and of the SVM.

#include <cmath>
#include <cstdio>

#include "common/numbers.hpp"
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

/// Train: seeds from 1-100, azimuths -30/0/30, distances 1.0-2.0 m. Test: seeds 101..,
/// azimuths -15/15 (and 45 with --full), distances between the training ones, other noise
/// seeds.
struct ShapesProtocol {
  int train_per_class, test_per_class;
  std::vector<double> train_az{-30, 0, 30}, train_d{1.0, 1.5, 2.0}, test_az, test_d;
};

ShapesProtocol shapes_protocol(const ExperimentOptions& o) {
  ShapesProtocol p;
  p.train_per_class = o.full ? 16 : 10;
  p.test_per_class = o.full ? 6 : 3;
  p.test_az = o.full ? std::vector<double>{-45, -15, 15, 45} : std::vector<double>{-15, 15};
  p.test_d = o.full ? std::vector<double>{1.25, 1.75, 2.25} : std::vector<double>{1.25, 1.75};
  return p;
}

/// What the steps produce, for the report.
struct ShapesRun {
  ShapesProtocol protocol;
  ShapeSampleOptions sample_options;
  std::vector<ShapeInstanceViews> train_instances;
  ShapeSamples train_all, train, test;
};

/// Training instances: those of seeds 1-100 that span each generator's sizes and proportions
/// (covering_shape_seeds); test instances: the next seeds as drawn, so every test instance
/// comes from the distribution the training set covers.
void render_samples(const ExperimentOptions& o, const Stopwatch& clock, ShapesRun& run) {
  const ShapesProtocol& p = run.protocol;
  run.sample_options.perception = default_online_options(o.threads);
  run.sample_options.threads = o.threads;
  run.train_instances =
      covering_shape_instances(p.train_per_class, 1, kTrainPool, p.train_az, p.train_d, o.seed);
  const auto test_instances =
      shape_instances(p.test_per_class, 101, p.test_az, p.test_d, o.seed + 500);
  run.train_all = render_shape_samples(run.train_instances, run.sample_options);
  run.test = render_shape_samples(test_instances, run.sample_options);
  if (o.progress)
    std::fprintf(stderr,
                 "shapes: %d training views (%zu points), %d test views (%zu points), "
                 "%.1f s\n",
                 run.train_all.views, run.train_all.labels.size(), run.test.views,
                 run.test.labels.size(), clock.seconds());
}

/// The two classifiers and the test's confusion matrices.
struct ShapesModels {
  recognition::SvmClassifier svm;
  recognition::ClusterClassifier clusters;
  nlohmann::json k_cv = nlohmann::json::object();  ///< k-means' cross-validated accuracy by k
};

ShapesModels train_classifiers(const ExperimentOptions& o, const Stopwatch& clock, ShapesRun& run) {
  ShapeTrainingOptions training;
  training.rows_per_class = o.full ? 1200 : 600;
  training.seed = o.seed;
  training.threads = o.threads;
  const int classes = int(shape_class_names().size());
  run.train = balance_classes(run.train_all, classes, training.rows_per_class);
  recognition::SvmClassifier svm = train_shape_svm(run.train, training);
  std::vector<ClusterCountScore> k_scores;
  recognition::ClusterClassifier clusters = train_shape_clusters(run.train, training, &k_scores);
  ShapesModels m{std::move(svm), std::move(clusters)};
  for (const ClusterCountScore& s : k_scores) m.k_cv[std::to_string(s.k)] = s.accuracy;
  if (o.progress)
    std::fprintf(stderr, "shapes: trained on %zu rows (C 2^%g, gamma 2^%g), %.1f s\n",
                 run.train.labels.size(), std::log2(m.svm.parameters().c),
                 std::log2(m.svm.parameters().gamma), clock.seconds());
  return m;
}

nlohmann::json details_json(const ShapesRun& run, const ShapesModels& m,
                            const recognition::ConfusionMatrix& svm_m,
                            const recognition::ConfusionMatrix& km_m) {
  const ShapesProtocol& p = run.protocol;
  nlohmann::json train_seeds = nlohmann::json::object();
  for (const ShapeInstanceViews& v : run.train_instances)
    train_seeds[procedural::shape_class_name(v.shape)].push_back(v.seed);
  const auto& cv = m.svm.cross_validation();
  const auto& perception = run.sample_options.perception;
  return {{"features", recognition::point_feature_name(perception.features.kind)},
          {"radius_m", perception.features.radius},
          {"sensor", run.sample_options.sensor.name},
          {"train",
           {{"instances_per_class", p.train_per_class},
            {"seed_pool", {1, kTrainPool}},
            {"seeds", train_seeds},
            {"azimuths_deg", p.train_az},
            {"distances_m", p.train_d},
            {"views", run.train_all.views},
            {"rows", run.train.labels.size()}}},
          {"test",
           {{"instances_per_class", p.test_per_class},
            {"first_seed", 101},
            {"azimuths_deg", p.test_az},
            {"distances_m", p.test_d},
            {"views", run.test.views},
            {"rows", run.test.labels.size()}}},
          {"svm",
           {{"log2_c", std::log2(m.svm.parameters().c)},
            {"log2_gamma", std::log2(m.svm.parameters().gamma)},
            {"cv_accuracy", cv.best_accuracy},
            {"support_vectors", m.svm.support_vectors()},
            {"confusion", svm_m.to_json()}}},
          {"kmeans",
           {{"k", m.clusters.kmeans().k()},
            {"k_cv_accuracy", m.k_cv},
            {"iterations", m.clusters.kmeans().iterations()},
            {"cluster_classes", m.clusters.cluster_classes()},
            {"confusion", km_m.to_json()}}}};
}

std::string markdown(const ShapesRun& run, const ShapesModels& m,
                     const recognition::ConfusionMatrix& svm_m,
                     const recognition::ConfusionMatrix& km_m) {
  std::string md = std::string(
                       "Per-point classes on noisy QVGA views of unseen instances (ground "
                       "truth: harness/shape_truth.hpp).\n\n| class | SVM (") +
                   recognition::point_feature_name(run.sample_options.perception.features.kind) +
                   ") | k-means on PFH (k = " + std::to_string(m.clusters.kmeans().k()) +
                   ") |\n|---|---|---|\n";
  for (int c = 0; c < int(shape_class_names().size()); ++c)
    md += "| " + shape_class_names()[std::size_t(c)] + " | " +
          fixed(100 * svm_m.class_accuracy(c), 1) + "% | " +
          fixed(100 * km_m.class_accuracy(c), 1) + "% |\n";
  md += "| all points | " + fixed(100 * svm_m.accuracy(), 1) + "% | " +
        fixed(100 * km_m.accuracy(), 1) +
        "% |\n\nBedkowski et al. report 60-70% for PFH + k-means; target >= 90% per class "
        "for the stronger classifier.\n\n";
  md += "### SVM confusion (rows: truth)\n\n" + svm_m.to_markdown() +
        "\n### k-means confusion (rows: truth)\n\n" + km_m.to_markdown();
  return md;
}

}  // namespace

ExperimentResult run_shapes_experiment(const ExperimentOptions& o) {
  Stopwatch clock;
  ShapesRun run;
  run.protocol = shapes_protocol(o);
  render_samples(o, clock, run);
  const ShapesModels m = train_classifiers(o, clock, run);

  std::vector<int> svm_labels;
  for (const auto& p : m.svm.predict(run.test.features, o.threads)) svm_labels.push_back(p.label);
  const recognition::FeatureRows test_pfh =
      feature_columns(run.test.features, 0, std::tuple_size<core::PfhSignature>::value);
  const std::vector<int> kmeans_labels = m.clusters.predict(test_pfh, o.threads);
  const recognition::ConfusionMatrix svm_m = evaluate(run.test, svm_labels);
  const recognition::ConfusionMatrix km_m = evaluate(run.test, kmeans_labels);

  ExperimentResult r;
  r.metrics["per_class_accuracy"] = svm_m.per_class_accuracy_json();
  r.metrics["min_class_accuracy"] = min_class_accuracy(svm_m);
  r.metrics["accuracy"] = svm_m.accuracy();
  r.metrics["kmeans_per_class_accuracy"] = km_m.per_class_accuracy_json();
  r.metrics["kmeans_accuracy"] = km_m.accuracy();
  r.targets["min_class_accuracy"] = 0.9;
  r.met = min_class_accuracy(svm_m) >= 0.9;
  r.details = details_json(run, m, svm_m, km_m);
  r.markdown = markdown(run, m, svm_m, km_m);
  return r;
}

}  // namespace kinsim::harness
