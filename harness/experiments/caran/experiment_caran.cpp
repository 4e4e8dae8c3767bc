/// `kinsim experiment caran` (Caran et al., Table 1): VFH + RBF SVM trained on noise-free views
/// of training instances standing alone, tested on noisy views of unseen instances standing in
/// a furnished room (walls, floor, other furniture partly hiding them). The test object's cloud
/// is cut out by the label image, as the dataset stores it. The descriptor (a fixed or a
/// distance-scaled normal radius) and the row (VFH alone or VFH with the view's metric extent)
/// are chosen on validation views: noisy room views of further training-side instances, never
/// the test instances.

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <utility>

#include "common/numbers.hpp"
#include "dataset/dataset_spec.hpp"
#include "harness/experiments/caran/caran_report.hpp"
#include "harness/experiments/caran/caran_rows.hpp"
#include "harness/experiments/experiment.hpp"
#include "harness/experiments/rendered_views.hpp"
#include "recognition/global/vfh_recognizer.hpp"

namespace kinsim::harness {

namespace {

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
    << "views: {azimuths_deg: " << number_list(p.azimuths)
    << ", distances: [1.0, 2.0, 3.5], sensor_height: 1.0}\n";
  if (test) s << "room: {half_extent: 4.0, wall_height: 2.6, furniture: 4, first_seed: 1000000}\n";
  s << "models:\n";
  for (const std::string& c : caran_classes()) {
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

CaranProtocol caran_protocol(const ExperimentOptions& options) {
  if (options.full) return {200, 44, caran_azimuths_deg()};  // scenes/dataset-caran.yaml's
  return {8, 4, {0, 45, 90, 135, 180, 225, 270, 315}};
}

using NamedDescriptor = std::pair<std::string, recognition::ObjectVfhOptions>;

std::vector<NamedDescriptor> caran_descriptors() {
  recognition::ObjectVfhOptions fixed_radius, scaled;
  scaled.normal_radius_per_metre = 0.03f;  // 5 cm to 1.7 m, then 3 cm per m: 10.5 cm at 3.5 m
  return {{"normals r = 5 cm", fixed_radius}, {"normals r = max(5 cm, 3 cm/m)", scaled}};
}

/// Each view set described once per descriptor ([descriptor][view]).
struct CaranViews {
  std::vector<std::vector<DatasetView>> train, validation, test;
};

/// Render once; describe once per descriptor (the dataset's samples are kept and reused).
CaranViews render_views(const ExperimentOptions& options, const CaranProtocol& p,
                        const std::vector<NamedDescriptor>& descriptors) {
  CaranViews v;
  for (const auto& [name, d] : descriptors) {
    v.train.push_back(
        rendered_views(options, "train", spec_yaml(p, options.seed, Split::kTrain), d));
    v.validation.push_back(rendered_views(options, "validation",
                                          spec_yaml(p, options.seed + 2, Split::kValidation), d));
    v.test.push_back(
        rendered_views(options, "test", spec_yaml(p, options.seed + 1, Split::kTest), d));
  }
  return v;
}

/// The rows tried: the VFH alone, the VFH with the raw extent, the VFH with every metric
/// figure (at a few weights against the VFH's bins), and, for reference only, the figures
/// alone (the chosen SVM is VFH-based).
std::vector<Candidate> candidate_rows(std::size_t descriptors) {
  std::vector<Candidate> rows;
  for (std::size_t d = 0; d < descriptors; ++d) {
    rows.push_back({d, true, false, false, false, 1});
    rows.push_back({d, true, true, false, false, 1});
    for (float w : {1.0f, 8.0f, 32.0f}) rows.push_back({d, true, true, true, true, w});
  }
  rows.push_back({0, false, true, true, true, 1});
  return rows;
}

/// One row's best grid point: its score on the validation views (worst class, overall) and
/// the SVM options that reached it.
struct RowChoice {
  std::pair<double, double> score{-1, -1};
  recognition::SvmTrainingOptions svm;
};

/// The rows' choice: the best VFH-based row, and each row's best grid point.
struct RowsChosen {
  std::size_t best = 0;
  RowChoice best_choice;
  std::vector<RowChoice> row_choice;
  nlohmann::json candidates = nlohmann::json::array();
};

/// C and gamma are chosen with the row on the validation views, not by cross-validation on the
/// noise-free training views: those reward a narrow kernel that fits clean views and fails the
/// noisy ones (measured: the cross-validated choice swung the far views' validation accuracy
/// between 52% and 92% as the figures' weight went from 8 to 32).
class RowSearch {
 public:
  RowSearch(const ExperimentOptions& options, const std::vector<NamedDescriptor>& descriptors,
            const CaranViews& views)
      : options_(options), descriptors_(descriptors), views_(views) {
    svm_.threads = options.threads;
    svm_.seed = options.seed;
  }

  /// The SVM options at one grid point.
  recognition::SvmTrainingOptions at(double lc, double lg) const {
    recognition::SvmTrainingOptions o = svm_;
    o.log2_c = {lc};
    o.log2_gamma = {lg};
    return o;
  }

  /// The row at every grid point, scored on the validation views: the best worst-class
  /// accuracy, then the best overall accuracy (first on ties, C major). `best` is that grid
  /// point's record.
  RowChoice score_row(const Candidate& c, nlohmann::json& best) const {
    const std::vector<DatasetView>& val = views_.validation[c.descriptor];
    RowChoice choice;
    for (double lc : kLog2C)
      for (double lg : kLog2Gamma) {
        const CandidateModel model = train_svm(views_.train[c.descriptor], c, at(lc, lg));
        const std::vector<int> predicted = predict(model, val);
        const recognition::ConfusionMatrix m = confusion(val, predicted);
        const std::pair<double, double> score{worst_class(m), m.accuracy()};
        if (score <= choice.score) continue;
        choice = {score, at(lc, lg)};
        best = {{"descriptor", descriptors_[c.descriptor].first},
                {"row", c.row_name()},
                {"chosen_svm", c.vfh},
                {"log2_c", lc},
                {"log2_gamma", lg},
                {"validation_per_class_accuracy", m.per_class_accuracy_json()},
                {"validation_accuracy", m.accuracy()},
                {"validation_accuracy_by_distance", accuracy_by_distance(val, predicted)}};
      }
    return choice;
  }

  RowsChosen choose(const std::vector<Candidate>& rows) const {
    RowsChosen out;
    out.row_choice.resize(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const Candidate& c = rows[k];
      nlohmann::json row_best;
      out.row_choice[k] = score_row(c, row_best);
      out.candidates.push_back(row_best);
      if (options_.progress)
        std::fprintf(stderr, "candidate %s, %s: validation worst class %.3f, overall %.3f, %s\n",
                     descriptors_[c.descriptor].first.c_str(), c.row_name().c_str(),
                     out.row_choice[k].score.first, out.row_choice[k].score.second,
                     row_best["validation_accuracy_by_distance"].dump().c_str());
      if (c.vfh && out.row_choice[k].score > out.best_choice.score) {
        out.best_choice = out.row_choice[k];
        out.best = k;
      }
    }
    return out;
  }

  /// The nearest training view's recognizer (the SVM is not used: a one-point grid).
  recognition::VfhRecognizer nearest_view(std::size_t descriptor) const {
    recognition::SvmTrainingOptions one_point = svm_;
    one_point.log2_c = {1};
    one_point.log2_gamma = {-5};
    return recognition::VfhRecognizer::train(view_database(views_.train[descriptor]),
                                             descriptors_[descriptor].second, one_point);
  }

 private:
  static constexpr double kLog2C[] = {1, 4, 7, 10}, kLog2Gamma[] = {-9, -6, -3, 0};
  const ExperimentOptions& options_;
  const std::vector<NamedDescriptor>& descriptors_;
  const CaranViews& views_;
  recognition::SvmTrainingOptions svm_;
};

/// The test views scored: the chosen SVM, the VFH alone and the nearest view, and the chosen
/// SVM's accuracy by distance and by the share of the object the room leaves in view.
CaranTest score_test(const std::vector<DatasetView>& test_views,
                     const std::vector<int>& chosen_labels, const std::vector<int>& vfh_labels,
                     const recognition::VfhRecognizer& nn) {
  const std::vector<std::string>& classes = caran_classes();
  CaranTest t;
  t.svm = confusion(test_views, chosen_labels);
  t.vfh = confusion(test_views, vfh_labels);
  t.by_distance = accuracy_by_distance(test_views, chosen_labels);
  t.views = test_views.size();
  for (std::size_t i = 0; i < test_views.size(); ++i) {
    const DatasetView& v = test_views[i];
    const int truth = class_of(v);
    const double visible = v.manifest.at("room").at("visible_fraction").get<double>();
    t.visible_sum += visible;
    t.occluded += visible < 1.0;
    int nn_label = -1;
    if (v.signature) {
      const std::string n = nn.nearest(*v.signature, 1).at(0).view->class_name;
      nn_label = static_cast<int>(std::find(classes.begin(), classes.end(), n) - classes.begin());
    } else {
      ++t.skipped;  // too few points left to describe: counted as a miss (rejected)
    }
    t.nn.add(truth, nn_label);
    const bool hit = chosen_labels[i] == truth;
    for (std::size_t b = 0; b + 1 < t.bands.size(); ++b)
      if (visible >= t.bands[b] && visible < t.bands[b + 1]) {
        ++t.band_total[b];
        t.band_hits[b] += hit;
      }
  }
  return t;
}

}  // namespace

ExperimentResult run_caran_experiment(const ExperimentOptions& options) {
  CaranOutcome o;
  o.protocol = caran_protocol(options);
  const std::vector<NamedDescriptor> descriptors = caran_descriptors();
  const CaranViews views = render_views(options, o.protocol, descriptors);
  const std::vector<Candidate> rows = candidate_rows(descriptors.size());
  const RowSearch search(options, descriptors, views);
  const RowsChosen chosen_rows = search.choose(rows);

  const Candidate& best_row = rows[chosen_rows.best];
  const std::size_t best_d = best_row.descriptor;
  const std::vector<DatasetView>& train_views = views.train[best_d];
  const std::vector<DatasetView>& test_views = views.test[best_d];
  const CandidateModel chosen = train_svm(train_views, best_row, chosen_rows.best_choice.svm);
  const std::vector<int> chosen_labels = predict(chosen, test_views);
  // Pure VFH beside it (the same descriptor, its own validated C and gamma), so the comparison
  // with Caran stays visible.
  std::size_t vfh_row = 0;
  while (rows[vfh_row].descriptor != best_d || rows[vfh_row].extent || rows[vfh_row].profile)
    ++vfh_row;  // the descriptor's first row is its VFH alone
  const CandidateModel vfh_only =
      train_svm(train_views, rows[vfh_row], chosen_rows.row_choice[vfh_row].svm);
  const std::vector<int> vfh_labels = predict(vfh_only, test_views);
  const recognition::VfhRecognizer nn = search.nearest_view(best_d);

  o.test = score_test(test_views, chosen_labels, vfh_labels, nn);
  o.candidates = chosen_rows.candidates;
  o.chosen_validation_per_class =
      chosen_rows.candidates[chosen_rows.best]["validation_per_class_accuracy"];
  o.chosen = descriptors[best_d].first + ", " + best_row.row_name();
  o.c = chosen.svm.parameters().c;
  o.gamma = chosen.svm.parameters().gamma;
  o.train_views = nn.database().size();
  o.validation_views = views.validation[best_d].size();
  return caran_result(o);
}

}  // namespace kinsim::harness
