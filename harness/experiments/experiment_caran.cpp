/// `kinsim experiment caran` (Caran et al., Table 1): VFH + RBF SVM trained on noise-free views
/// of training instances standing alone, tested on noisy views of unseen instances standing in
/// a furnished room (walls, floor, other furniture partly hiding them). The test object's cloud
/// is cut out by the label image, as the dataset stores it. The descriptor (a fixed or a
/// distance-scaled normal radius) and the row (VFH alone or VFH with the view's metric extent)
/// are chosen on validation views: noisy room views of further training-side instances, never
/// the test instances.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

#include "dataset/dataset_spec.hpp"
#include "harness/experiments/experiment.hpp"
#include "harness/experiments/rendered_views.hpp"
#include "harness/pictures/svg_plot.hpp"
#include "recognition/evaluation/confusion_matrix.hpp"
#include "recognition/global/height_profile.hpp"
#include "recognition/global/vfh_recognizer.hpp"
#include "recognition/global/view_extent.hpp"

namespace kinsim::harness {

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

/// Where the validation instances' seeds start: past every training seed, below the test's.
constexpr int kValidationFirstSeed = 50000;

enum class Split { kTrain, kValidation, kTest };

std::string spec_yaml(const CaranProtocol& p, std::uint64_t seed, Split split) {
  const bool test = split != Split::kTrain;
  const char* name = split == Split::kTrain  ? "training"
                     : split == Split::kTest ? "test"
                                             : "validation";
  std::ostringstream s;
  s << "# kinsim experiment caran: " << name << " views\n"
    << "description: \"caran "
    << (split == Split::kTest ? "test, unseen instances, Kinect noise, in a furnished room"
        : test                ? "validation, held-out instances, Kinect noise, in a furnished room"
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
        << ", first_seed: " << (split == Split::kTest ? 100000 : kValidationFirstSeed)
        << ", split: " << (split == Split::kTest ? "test" : "validation")
        << ", noise: kinect, room: true}\n";
    else
      s << "  - {generator: " << c << ", count: " << p.train_per_class
        << ", first_seed: 0, split: train, noise: none}\n";
  }
  return s.str();
}

int class_of(const DatasetView& v) {
  return static_cast<int>(std::find(kClasses.begin(), kClasses.end(), v.record.class_name) -
                          kClasses.begin());
}

/// One way of describing a view: the object VFH's settings (an index into the experiment's
/// descriptors) and which metric figures follow the VFH in the SVM's row. The SVM scales every
/// column to [0, 1] on the training rows; the figures' columns are stretched to [0, weight]
/// (SvmTrainingOptions::column_weights): 35 figures beside the VFH's 308 bins weigh little in
/// the RBF kernel's distance otherwise.
struct Candidate {
  std::size_t descriptor = 0;
  bool vfh = true;
  bool extent = false;   ///< view_extent: top, height, width
  bool profile = false;  ///< height_profile: share and width per height band
  bool range = false;    ///< the object's median range from the sensor
  float weight = 1;
  std::string row_name() const {
    std::string n = vfh ? "VFH" : "";
    const auto add = [&](const char* f) { n += (n.empty() ? "" : " + ") + std::string(f); };
    if (extent) add("extent");
    if (profile) add("height profile");
    if (range) add("range");
    if (weight != 1 && (extent || profile || range)) {
      char w[48];
      std::snprintf(w, sizeof w, " (figures weigh %g)", weight);
      n += w;
    }
    return n;
  }
};

/// The view's SVM row, or none when the view has no VFH (or lacks a figure the row wants).
std::optional<std::vector<float>> row_of(const DatasetView& v, const Candidate& c) {
  if (!v.signature || (c.extent && !v.extent) || (c.profile && !v.profile)) return std::nullopt;
  std::vector<float> row;
  if (c.vfh) row.assign(v.signature->begin(), v.signature->end());
  if (c.extent)
    for (float x : v.extent->figures()) row.push_back(x);
  if (c.profile)
    for (float x : v.profile->figures()) row.push_back(x);
  if (c.range) row.push_back(v.range);
  return row;
}

/// An SVM over one candidate's rows.
struct CandidateModel {
  Candidate candidate;
  recognition::SvmClassifier svm;
};

CandidateModel train_svm(const std::vector<DatasetView>& train, const Candidate& c,
                         recognition::SvmTrainingOptions options) {
  const std::size_t vfh_columns = c.vfh ? std::tuple_size_v<core::VfhSignature> : 0;
  const std::size_t columns = vfh_columns + (c.extent ? recognition::kViewExtentFigures : 0) +
                              (c.profile ? recognition::kHeightProfileFigures : 0) +
                              (c.range ? 1 : 0);
  recognition::FeatureRows rows(columns);
  std::vector<int> labels;
  for (const DatasetView& v : train)
    if (const auto row = row_of(v, c)) {
      rows.push_back(row->begin(), row->end());
      labels.push_back(class_of(v));
    }
  options.column_weights.assign(columns, c.weight);
  std::fill_n(options.column_weights.begin(), vfh_columns, 1.0f);
  return {c, recognition::SvmClassifier::train(rows, labels, options)};
}

/// Each view's predicted class (-1: no row, counted as rejected).
std::vector<int> predict(const CandidateModel& model, const std::vector<DatasetView>& views) {
  std::vector<int> out;
  for (const DatasetView& v : views) {
    const auto row = row_of(v, model.candidate);
    out.push_back(row ? model.svm.predict(row->data()).label : -1);
  }
  return out;
}

recognition::ConfusionMatrix confusion(const std::vector<DatasetView>& views,
                                       const std::vector<int>& predicted) {
  recognition::ConfusionMatrix m(kClasses);
  for (std::size_t i = 0; i < views.size(); ++i) m.add(class_of(views[i]), predicted[i]);
  return m;
}

/// Accuracy per view distance, keyed "1.0", "2.0", "3.5".
nlohmann::json accuracy_by_distance(const std::vector<DatasetView>& views,
                                    const std::vector<int>& predicted) {
  std::map<double, std::pair<std::size_t, std::size_t>> hits;  // hits, views
  for (std::size_t i = 0; i < views.size(); ++i) {
    hits[views[i].record.distance].first += predicted[i] == class_of(views[i]);
    ++hits[views[i].record.distance].second;
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [d, hv] : hits) {
    char key[32];
    std::snprintf(key, sizeof key, "%.1f", d);
    out[key] = double(hv.first) / double(hv.second);
  }
  return out;
}

double worst_class(const recognition::ConfusionMatrix& m) {
  double worst = 1;
  for (std::size_t c = 0; c < kClasses.size(); ++c)
    worst = std::min(worst, m.class_accuracy(static_cast<int>(c)));
  return worst;
}

}  // namespace

ExperimentResult run_caran_experiment(const ExperimentOptions& options) {
  CaranProtocol p;
  if (options.full) {
    p = {200, 44, caran_azimuths_deg()};  // scenes/dataset-caran.yaml's instances and views
  } else {
    p = {8, 4, {0, 45, 90, 135, 180, 225, 270, 315}};
  }
  recognition::ObjectVfhOptions fixed, scaled;
  scaled.normal_radius_per_metre = 0.03f;  // 5 cm to 1.7 m, then 3 cm per m: 10.5 cm at 3.5 m
  const std::vector<std::pair<std::string, recognition::ObjectVfhOptions>> descriptors = {
      {"normals r = 5 cm", fixed}, {"normals r = max(5 cm, 3 cm/m)", scaled}};

  recognition::SvmTrainingOptions svm;
  svm.threads = options.threads;
  svm.seed = options.seed;
  // C and gamma are chosen with the row on the validation views, not by cross-validation on
  // the noise-free training views: those reward a narrow kernel that fits clean views and
  // fails the noisy ones (measured: the cross-validated choice swung the far views' validation
  // accuracy between 52% and 92% as the figures' weight went from 8 to 32).
  const std::vector<double> log2_c = {1, 4, 7, 10}, log2_gamma = {-9, -6, -3, 0};

  // Render once; describe once per descriptor (the dataset's samples are kept and reused).
  std::vector<std::vector<DatasetView>> train, validation, test;
  for (const auto& [name, d] : descriptors) {
    train.push_back(rendered_views(options, "train", spec_yaml(p, options.seed, Split::kTrain), d));
    validation.push_back(rendered_views(options, "validation",
                                        spec_yaml(p, options.seed + 2, Split::kValidation), d));
    test.push_back(
        rendered_views(options, "test", spec_yaml(p, options.seed + 1, Split::kTest), d));
  }
  // The rows tried: the VFH alone, the VFH with the raw extent, the VFH with every metric
  // figure (at a few weights against the VFH's bins), and, for reference only, the figures
  // alone (the chosen SVM is VFH-based).
  std::vector<Candidate> rows;
  for (std::size_t d = 0; d < descriptors.size(); ++d) {
    rows.push_back({d, true, false, false, false, 1});
    rows.push_back({d, true, true, false, false, 1});
    for (float w : {1.0f, 8.0f, 32.0f}) rows.push_back({d, true, true, true, true, w});
  }
  rows.push_back({0, false, true, true, true, 1});
  // Each row at each grid point is scored on the validation views: the best worst-class
  // accuracy, then the best overall accuracy (first on ties, C major).
  struct Choice {
    std::pair<double, double> score{-1, -1};
    recognition::SvmTrainingOptions svm;
  };
  const auto at = [&](double lc, double lg) {
    recognition::SvmTrainingOptions o = svm;
    o.log2_c = {lc};
    o.log2_gamma = {lg};
    return o;
  };
  nlohmann::json candidates = nlohmann::json::array();
  std::size_t best = 0;
  Choice best_choice;
  std::vector<Choice> row_choice(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Candidate& c = rows[k];
    const std::vector<DatasetView>& val = validation[c.descriptor];
    nlohmann::json row_best;
    for (double lc : log2_c)
      for (double lg : log2_gamma) {
        const CandidateModel model = train_svm(train[c.descriptor], c, at(lc, lg));
        const std::vector<int> predicted = predict(model, val);
        const recognition::ConfusionMatrix m = confusion(val, predicted);
        const std::pair<double, double> score{worst_class(m), m.accuracy()};
        if (score <= row_choice[k].score) continue;
        row_choice[k] = {score, at(lc, lg)};
        row_best = {{"descriptor", descriptors[c.descriptor].first},
                    {"row", c.row_name()},
                    {"chosen_svm", c.vfh},
                    {"log2_c", lc},
                    {"log2_gamma", lg},
                    {"validation_per_class_accuracy", m.per_class_accuracy_json()},
                    {"validation_accuracy", m.accuracy()},
                    {"validation_accuracy_by_distance", accuracy_by_distance(val, predicted)}};
      }
    candidates.push_back(row_best);
    if (options.progress)
      std::fprintf(stderr, "candidate %s, %s: validation worst class %.3f, overall %.3f, %s\n",
                   descriptors[c.descriptor].first.c_str(), c.row_name().c_str(),
                   row_choice[k].score.first, row_choice[k].score.second,
                   row_best["validation_accuracy_by_distance"].dump().c_str());
    if (c.vfh && row_choice[k].score > best_choice.score) {
      best_choice = row_choice[k];
      best = k;
    }
  }
  const Candidate& best_row = rows[best];
  const std::size_t best_d = best_row.descriptor;
  const std::vector<DatasetView>& train_views = train[best_d];
  const std::vector<DatasetView>& test_views = test[best_d];
  const CandidateModel chosen = train_svm(train_views, best_row, best_choice.svm);
  const std::vector<int> chosen_labels = predict(chosen, test_views);
  // Pure VFH beside it (the same descriptor, its own validated C and gamma), so the comparison
  // with Caran stays visible.
  std::size_t vfh_row = 0;
  while (rows[vfh_row].descriptor != best_d || rows[vfh_row].extent || rows[vfh_row].profile)
    ++vfh_row;  // the descriptor's first row is its VFH alone
  const CandidateModel vfh_only = train_svm(train_views, rows[vfh_row], row_choice[vfh_row].svm);
  const std::vector<int> vfh_labels = predict(vfh_only, test_views);
  const recognition::VfhRecognizer nn = [&] {
    recognition::SvmTrainingOptions one_point = svm;  // the SVM is not used: a one-point grid
    one_point.log2_c = {1};
    one_point.log2_gamma = {-5};
    return recognition::VfhRecognizer::train(view_database(train_views), descriptors[best_d].second,
                                             one_point);
  }();

  recognition::ConfusionMatrix svm_matrix = confusion(test_views, chosen_labels);
  recognition::ConfusionMatrix vfh_matrix = confusion(test_views, vfh_labels);
  recognition::ConfusionMatrix nn_matrix(kClasses);
  const nlohmann::json by_distance = accuracy_by_distance(test_views, chosen_labels);
  // Accuracy against the share of the object the room leaves in view.
  const std::vector<double> bands = {0.0, 0.5, 0.75, 0.9, 1.0001};
  std::vector<std::size_t> band_total(bands.size() - 1), band_hits(bands.size() - 1);
  std::size_t occluded = 0, skipped = 0;
  double visible_sum = 0;
  for (std::size_t i = 0; i < test_views.size(); ++i) {
    const DatasetView& v = test_views[i];
    const int truth = class_of(v);
    const double visible = v.manifest.at("room").at("visible_fraction").get<double>();
    visible_sum += visible;
    occluded += visible < 1.0;
    int nn_label = -1;
    if (v.signature) {
      const std::string n = nn.nearest(*v.signature, 1).at(0).view->class_name;
      nn_label =
          static_cast<int>(std::find(kClasses.begin(), kClasses.end(), n) - kClasses.begin());
    } else {
      ++skipped;  // too few points left to describe: counted as a miss (rejected)
    }
    nn_matrix.add(truth, nn_label);
    const bool hit = chosen_labels[i] == truth;
    for (std::size_t b = 0; b + 1 < bands.size(); ++b)
      if (visible >= bands[b] && visible < bands[b + 1]) {
        ++band_total[b];
        band_hits[b] += hit;
      }
  }

  ExperimentResult r;
  r.metrics["per_class_accuracy"] = svm_matrix.per_class_accuracy_json();
  r.metrics["accuracy"] = svm_matrix.accuracy();
  r.metrics["vfh_only_per_class_accuracy"] = vfh_matrix.per_class_accuracy_json();
  r.metrics["vfh_only_accuracy"] = vfh_matrix.accuracy();
  r.metrics["nearest_view_per_class_accuracy"] = nn_matrix.per_class_accuracy_json();
  r.metrics["nearest_view_accuracy"] = nn_matrix.accuracy();
  r.metrics["accuracy_by_distance"] = by_distance;
  r.metrics["test_views"] = test_views.size();
  r.metrics["test_views_occluded"] = occluded;
  r.metrics["test_views_undescribed"] = skipped;
  r.metrics["mean_visible_fraction"] = test_views.empty() ? 0.0 : visible_sum / test_views.size();
  r.metrics["train_views"] = nn.database().size();
  r.metrics["validation_views"] = validation[best_d].size();
  r.metrics["validation_per_class_accuracy"] = candidates[best]["validation_per_class_accuracy"];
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
  const std::string chosen_name = descriptors[best_d].first + ", " + best_row.row_name();
  r.details = {
      {"svm_confusion", svm_matrix.to_json()},
      {"vfh_only_confusion", vfh_matrix.to_json()},
      {"nearest_view_confusion", nn_matrix.to_json()},
      {"accuracy_by_visible_fraction", band_json},
      {"candidates", candidates},
      {"chosen", chosen_name},
      {"svm", {{"c", chosen.svm.parameters().c}, {"gamma", chosen.svm.parameters().gamma}}},
      {"protocol",
       {{"train", "noise-free views, chair/bookshelf/table seeds 0.." +
                      std::to_string(p.train_per_class - 1) + " per class, no room"},
        {"validation", "Kinect noise, held-out seeds " + std::to_string(kValidationFirstSeed) +
                           ".." + std::to_string(kValidationFirstSeed + p.test_per_class - 1) +
                           " per class, in the room: chooses the candidate"},
        {"test", "Kinect noise, unseen seeds 100000.." +
                     std::to_string(100000 + p.test_per_class - 1) +
                     " per class, in a room (walls at 4 m, 4 other furniture pieces)"},
        {"azimuths_deg", p.azimuths},
        {"distances", {1.0, 2.0, 3.5}},
        {"sensor", "kinect-qvga"},
        {"specs", {"train.yaml", "validation.yaml", "test.yaml"}}}}};

  std::ostringstream md;
  md << "RBF SVM (row, C and gamma chosen on the validation views), trained on "
     << nn.database().size() << " noise-free views of " << p.train_per_class
     << " instances per class; tested on " << test_views.size() << " Kinect-noise views of "
     << p.test_per_class << " unseen instances per class in a furnished room (" << occluded
     << " views partly hidden; mean visible share "
     << r.metrics["mean_visible_fraction"].get<double>() << "). Chosen on "
     << validation[best_d].size()
     << " validation views (held-out instances, same room): " << chosen_name
     << ".\n\n| class | Caran Table 1 | kinsim chosen SVM | kinsim VFH + SVM | "
     << "kinsim VFH + chi-square 1-NN |\n|---|---|---|---|---|\n";
  char line[200];
  for (std::size_t c = 0; c < kClasses.size(); ++c) {
    const int k = static_cast<int>(c);
    std::snprintf(line, sizeof line, "| %s | %.0f%% | %.1f%% | %.1f%% | %.1f%% |\n",
                  kClasses[c].c_str(), 100 * kCaranTable1[c], 100 * svm_matrix.class_accuracy(k),
                  100 * vfh_matrix.class_accuracy(k), 100 * nn_matrix.class_accuracy(k));
    md << line;
  }
  md << "\nTarget: at least 95% per class (the chosen SVM).\n\n### Accuracy by distance\n\n"
     << "| distance (m) | accuracy |\n|---|---|\n";
  for (const auto& [d, accuracy] : by_distance.items()) {
    std::snprintf(line, sizeof line, "| %s | %.1f%% |\n", d.c_str(),
                  100.0 * accuracy.get<double>());
    md << line;
  }
  md << "\n### Confusion matrix (chosen SVM)\n\n" << svm_matrix.to_markdown();
  r.markdown = md.str();
  Plot plot;
  plot.title = "caran: accuracy against the visible share of the object";
  plot.x_label = "visible share of the object (band centre)";
  plot.y_label = "accuracy";
  plot.series.push_back(series);
  r.plots.push_back({"accuracy_by_visibility.svg", plot.svg()});
  return r;
}

}  // namespace kinsim::harness
