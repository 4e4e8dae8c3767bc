/// `kinsim experiment caran` (Caran et al., Table 1): VFH + RBF SVM trained on noise-free views
/// of training instances standing alone, tested on noisy views of unseen instances standing in
/// a furnished room (walls, floor, other furniture partly hiding them). The test object's cloud
/// is cut out by the label image, as the dataset stores it.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "harness/experiment.hpp"
#include "harness/rendered_views.hpp"
#include "harness/svg_plot.hpp"
#include "recognition/evaluation/confusion_matrix.hpp"
#include "recognition/global/vfh_recognizer.hpp"
#include "render/dataset/dataset_spec.hpp"

namespace kinsim::cli {

namespace {

const std::vector<std::string> kClasses = {"chair", "bookshelf", "table"};
/// Caran et al., Table 1 (VFH + SVM on rendered ModelNet views, tested on Kinect scans).
const std::vector<double> kCaranTable1 = {0.97, 0.88, 0.83};

struct CaranProtocol {
  int train_per_class, test_per_class;
  std::vector<double> azimuths;
};

std::string numbers(const std::vector<double>& v) {
  std::ostringstream s;
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  return "[" + s.str() + "]";
}

std::string spec_yaml(const CaranProtocol& p, std::uint64_t seed, bool test) {
  std::ostringstream s;
  s << "# kinsim experiment caran: " << (test ? "test" : "training") << " views\n"
    << "description: \"caran "
    << (test ? "test, unseen instances, Kinect noise, in a furnished room"
             : "training, noise-free views of training instances")
    << "\""
    << "\nseed: " << seed << "\nsensors: [kinect-qvga]\n"
    << "views: {azimuths_deg: " << numbers(p.azimuths)
    << ", distances: [1.0, 2.0, 3.5], sensor_height: 1.0}\n";
  if (test) s << "room: {half_extent: 4.0, wall_height: 2.6, furniture: 4, first_seed: 1000000}\n";
  s << "models:\n";
  for (const std::string& c : kClasses) {
    if (test)
      s << "  - {generator: " << c << ", count: " << p.test_per_class
        << ", first_seed: 100000, split: test, noise: kinect, room: true}\n";
    else
      s << "  - {generator: " << c << ", count: " << p.train_per_class
        << ", first_seed: 0, split: train, noise: none}\n";
  }
  return s.str();
}

core::VfhSignature signature_of(const DatasetView& v) {
  return *v.signature;
}

}  // namespace

ExperimentResult run_caran_experiment(const ExperimentOptions& options) {
  CaranProtocol p;
  if (options.full) {
    p = {200, 44, caran_azimuths_deg()};  // scenes/dataset-caran.yaml's instances and views
  } else {
    p = {8, 4, {0, 45, 90, 135, 180, 225, 270, 315}};
  }
  const std::vector<DatasetView> train =
      rendered_views(options, "train", spec_yaml(p, options.seed, false));
  const std::vector<DatasetView> test =
      rendered_views(options, "test", spec_yaml(p, options.seed + 1, true));

  recognition::SvmTrainingOptions svm;
  svm.threads = options.threads;
  svm.seed = options.seed;
  if (options.full) {  // 28,800 views: a coarser grid keeps the search to hours, not days
    svm.log2_c = {1, 5, 9};
    svm.log2_gamma = {-7, -5, -3};
    svm.folds = 3;
  }
  const recognition::VfhRecognizer model =
      recognition::VfhRecognizer::train(view_database(train), {}, svm);

  recognition::ConfusionMatrix svm_matrix(kClasses), nn_matrix(kClasses);
  // Accuracy against the share of the object the room leaves in view.
  const std::vector<double> bands = {0.0, 0.5, 0.75, 0.9, 1.0001};
  std::vector<std::size_t> band_total(bands.size() - 1), band_hits(bands.size() - 1);
  std::size_t occluded = 0, skipped = 0;
  double visible_sum = 0;
  for (const DatasetView& v : test) {
    const int truth = static_cast<int>(
        std::find(kClasses.begin(), kClasses.end(), v.record.class_name) - kClasses.begin());
    const double visible = v.manifest.at("room").at("visible_fraction").get<double>();
    visible_sum += visible;
    occluded += visible < 1.0;
    int svm_label = -1, nn_label = -1;
    if (v.signature) {
      const core::VfhSignature s = signature_of(v);
      const std::string c = model.classify(s).class_name;
      svm_label =
          static_cast<int>(std::find(kClasses.begin(), kClasses.end(), c) - kClasses.begin());
      const std::string n = model.nearest(s, 1).at(0).view->class_name;
      nn_label =
          static_cast<int>(std::find(kClasses.begin(), kClasses.end(), n) - kClasses.begin());
    } else {
      ++skipped;  // too few points left to describe: counted as a miss (rejected)
    }
    svm_matrix.add(truth, svm_label);
    nn_matrix.add(truth, nn_label);
    for (std::size_t b = 0; b + 1 < bands.size(); ++b)
      if (visible >= bands[b] && visible < bands[b + 1]) {
        ++band_total[b];
        band_hits[b] += svm_label == truth;
      }
  }

  ExperimentResult r;
  r.metrics["per_class_accuracy"] = svm_matrix.per_class_accuracy_json();
  r.metrics["accuracy"] = svm_matrix.accuracy();
  r.metrics["nearest_view_per_class_accuracy"] = nn_matrix.per_class_accuracy_json();
  r.metrics["nearest_view_accuracy"] = nn_matrix.accuracy();
  r.metrics["test_views"] = test.size();
  r.metrics["test_views_occluded"] = occluded;
  r.metrics["test_views_undescribed"] = skipped;
  r.metrics["mean_visible_fraction"] = test.empty() ? 0.0 : visible_sum / test.size();
  r.metrics["train_views"] = model.database().size();
  r.metrics["svm_cv_accuracy"] = model.svm().cross_validation().best_accuracy;
  r.met = true;
  for (std::size_t c = 0; c < kClasses.size(); ++c) {
    r.targets["per_class_accuracy"][kClasses[c]] = 0.95;
    r.met = r.met && svm_matrix.class_accuracy(static_cast<int>(c)) >= 0.95;
  }
  nlohmann::json band_json = nlohmann::json::array();
  PlotSeries series{"VFH + SVM", {}, {}, "#1f77b4", true, false};
  for (std::size_t b = 0; b + 1 < bands.size(); ++b) {
    const double acc = band_total[b] ? double(band_hits[b]) / double(band_total[b]) : NAN;
    band_json.push_back({{"visible_from", bands[b]},
                         {"visible_to", std::min(1.0, bands[b + 1])},
                         {"views", band_total[b]},
                         {"accuracy", band_total[b] ? nlohmann::json(acc) : nlohmann::json()}});
    if (band_total[b]) {
      series.x.push_back(0.5 * (bands[b] + std::min(1.0, bands[b + 1])));
      series.y.push_back(acc);
    }
  }
  r.details = {{"svm_confusion", svm_matrix.to_json()},
               {"nearest_view_confusion", nn_matrix.to_json()},
               {"accuracy_by_visible_fraction", band_json},
               {"svm",
                {{"c", model.svm().parameters().c},
                 {"gamma", model.svm().parameters().gamma},
                 {"folds", svm.folds}}},
               {"protocol",
                {{"train", "noise-free views, chair/bookshelf/table seeds 0.." +
                               std::to_string(p.train_per_class - 1) + " per class, no room"},
                 {"test", "Kinect noise, unseen seeds 100000.." +
                              std::to_string(100000 + p.test_per_class - 1) +
                              " per class, in a room (walls at 4 m, 4 other furniture pieces)"},
                 {"azimuths_deg", p.azimuths},
                 {"distances", {1.0, 2.0, 3.5}},
                 {"sensor", "kinect-qvga"},
                 {"specs", {"train.yaml", "test.yaml"}}}}};

  std::ostringstream md;
  md << "VFH + RBF SVM (C, gamma by " << svm.folds << "-fold cross-validation on the training "
     << "views), trained on " << model.database().size() << " noise-free views of "
     << p.train_per_class << " instances per class; tested on " << test.size()
     << " Kinect-noise views of " << p.test_per_class
     << " unseen instances per class in a furnished room (" << occluded
     << " views partly hidden; mean visible share "
     << r.metrics["mean_visible_fraction"].get<double>()
     << ").\n\n| class | Caran Table 1 | kinsim VFH + SVM | kinsim VFH + chi-square 1-NN |\n"
     << "|---|---|---|---|\n";
  char line[160];
  for (std::size_t c = 0; c < kClasses.size(); ++c) {
    std::snprintf(line, sizeof line, "| %s | %.0f%% | %.1f%% | %.1f%% |\n", kClasses[c].c_str(),
                  100 * kCaranTable1[c], 100 * svm_matrix.class_accuracy(static_cast<int>(c)),
                  100 * nn_matrix.class_accuracy(static_cast<int>(c)));
    md << line;
  }
  md << "\nTarget: at least 95% per class (VFH + SVM).\n\n### Confusion matrix (VFH + SVM)\n\n"
     << svm_matrix.to_markdown();
  r.markdown = md.str();
  Plot plot;
  plot.title = "caran: accuracy against the visible share of the object";
  plot.x_label = "visible share of the object (band centre)";
  plot.y_label = "accuracy";
  plot.series.push_back(series);
  r.plots.push_back({"accuracy_by_visibility.svg", plot.svg()});
  return r;
}

}  // namespace kinsim::cli
