#include "harness/experiments/caran/caran_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/numbers.hpp"
#include "harness/pictures/svg_plot.hpp"

namespace kinsim::harness {

namespace {

/// Caran et al., Table 1 (VFH + SVM on rendered ModelNet views, tested on Kinect scans).
const std::vector<double> kCaranTable1 = {0.97, 0.88, 0.83};

void add_metrics(const CaranOutcome& o, ExperimentResult& r) {
  const CaranTest& t = o.test;
  r.metrics["per_class_accuracy"] = t.svm.per_class_accuracy_json();
  r.metrics["accuracy"] = t.svm.accuracy();
  r.metrics["vfh_only_per_class_accuracy"] = t.vfh.per_class_accuracy_json();
  r.metrics["vfh_only_accuracy"] = t.vfh.accuracy();
  r.metrics["nearest_view_per_class_accuracy"] = t.nn.per_class_accuracy_json();
  r.metrics["nearest_view_accuracy"] = t.nn.accuracy();
  r.metrics["accuracy_by_distance"] = t.by_distance;
  r.metrics["test_views"] = t.views;
  r.metrics["test_views_occluded"] = t.occluded;
  r.metrics["test_views_undescribed"] = t.skipped;
  r.metrics["mean_visible_fraction"] = t.views == 0 ? 0.0 : t.visible_sum / t.views;
  r.metrics["train_views"] = o.train_views;
  r.metrics["validation_views"] = o.validation_views;
  r.metrics["validation_per_class_accuracy"] = o.chosen_validation_per_class;
  r.met = true;
  const std::vector<std::string>& classes = caran_classes();
  for (std::size_t c = 0; c < classes.size(); ++c) {
    r.targets["per_class_accuracy"][classes[c]] = 0.95;
    r.met = r.met && t.svm.class_accuracy(static_cast<int>(c)) >= 0.95;
  }
}

/// The visibility bands as JSON, and their accuracies as a plot series.
nlohmann::json visibility_bands(const CaranTest& t, PlotSeries& series) {
  nlohmann::json band_json = nlohmann::json::array();
  for (std::size_t b = 0; b + 1 < t.bands.size(); ++b) {
    const double acc = t.band_total[b] ? double(t.band_hits[b]) / double(t.band_total[b]) : NAN;
    band_json.push_back({{"visible_from", t.bands[b]},
                         {"visible_to", std::min(1.0, t.bands[b + 1])},
                         {"views", t.band_total[b]},
                         {"accuracy", t.band_total[b] ? nlohmann::json(acc) : nlohmann::json()}});
    if (t.band_total[b]) {
      series.x.push_back(0.5 * (t.bands[b] + std::min(1.0, t.bands[b + 1])));
      series.y.push_back(acc);
    }
  }
  return band_json;
}

nlohmann::json protocol_json(const CaranProtocol& p) {
  return {{"train", "noise-free views, chair/bookshelf/table seeds 0.." +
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
          {"specs", {"train.yaml", "validation.yaml", "test.yaml"}}};
}

std::string markdown(const CaranOutcome& o, double mean_visible) {
  const CaranTest& t = o.test;
  const CaranProtocol& p = o.protocol;
  std::ostringstream md;
  md << "RBF SVM (row, C and gamma chosen on the validation views), trained on " << o.train_views
     << " noise-free views of " << p.train_per_class << " instances per class; tested on "
     << t.views << " Kinect-noise views of " << p.test_per_class
     << " unseen instances per class in a furnished room (" << t.occluded
     << " views partly hidden; mean visible share " << mean_visible << "). Chosen on "
     << o.validation_views << " validation views (held-out instances, same room): " << o.chosen
     << ".\n\n| class | Caran Table 1 | kinsim chosen SVM | kinsim VFH + SVM | "
     << "kinsim VFH + chi-square 1-NN |\n|---|---|---|---|---|\n";
  const std::vector<std::string>& classes = caran_classes();
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const int k = static_cast<int>(c);
    md << "| " << classes[c] << " | " << fixed(100 * kCaranTable1[c], 0) << "% | "
       << fixed(100 * t.svm.class_accuracy(k), 1) << "% | "
       << fixed(100 * t.vfh.class_accuracy(k), 1) << "% | "
       << fixed(100 * t.nn.class_accuracy(k), 1) << "% |\n";
  }
  md << "\nTarget: at least 95% per class (the chosen SVM).\n\n### Accuracy by distance\n\n"
     << "| distance (m) | accuracy |\n|---|---|\n";
  for (const auto& [d, accuracy] : t.by_distance.items())
    md << "| " << d << " | " << fixed(100.0 * accuracy.get<double>(), 1) << "% |\n";
  md << "\n### Confusion matrix (chosen SVM)\n\n" << t.svm.to_markdown();
  return md.str();
}

}  // namespace

ExperimentResult caran_result(const CaranOutcome& o) {
  ExperimentResult r;
  add_metrics(o, r);
  PlotSeries series{"VFH + SVM", {}, {}, "#1f77b4", true, false};
  const nlohmann::json bands = visibility_bands(o.test, series);
  r.details = {{"svm_confusion", o.test.svm.to_json()},
               {"vfh_only_confusion", o.test.vfh.to_json()},
               {"nearest_view_confusion", o.test.nn.to_json()},
               {"accuracy_by_visible_fraction", bands},
               {"candidates", o.candidates},
               {"chosen", o.chosen},
               {"svm", {{"c", o.c}, {"gamma", o.gamma}}},
               {"protocol", protocol_json(o.protocol)}};
  r.markdown = markdown(o, r.metrics["mean_visible_fraction"].get<double>());
  Plot plot;
  plot.title = "caran: accuracy against the visible share of the object";
  plot.x_label = "visible share of the object (band centre)";
  plot.y_label = "accuracy";
  plot.series.push_back(series);
  r.plots.push_back({"accuracy_by_visibility.svg", plot.svg()});
  return r;
}

}  // namespace kinsim::harness
