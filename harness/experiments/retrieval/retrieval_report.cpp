#include "harness/experiments/retrieval/retrieval_report.hpp"

#include <algorithm>
#include <cstdio>

#include "harness/experiments/retrieval/retrieval_settings.hpp"
#include "harness/pictures/svg_plot.hpp"

namespace kinsim::harness {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

/// Divides the diagnosis's counts: its number of compared views, 1 when none was.
double compared_views(const MissDiagnosis& d) {
  return d.compared ? double(d.compared) : 1.0;
}

void add_metrics(const RetrievalOutcome& o, ExperimentResult& r) {
  const double n_db = static_cast<double>(o.database_views);
  r.metrics["self_retrieval_first"] = o.database_views ? double(o.self.first) / n_db : 0.0;
  r.metrics["self_retrieval_distance0"] = o.database_views ? double(o.self.exact) / n_db : 0.0;
  r.metrics["unseen_same_instance_top3"] = o.counts.instance_top(3);
  r.metrics["unseen_same_instance_top1"] = o.counts.instance_top(1);
  r.metrics["unseen_same_class_top1"] = o.counts.class_top(1);
  r.metrics["per_class_accuracy"] = o.counts.top3_by_class();  // same instance in the top 3
  r.metrics["unseen_same_instance_top3_by_distance"] = o.counts.top3_by_distance();
  r.metrics["validation_same_instance_top3"] = o.validation_top3;
  r.metrics["database_views"] = o.database_views;
  r.metrics["validation_views"] = o.validation_views;
  r.metrics["query_views"] = o.query_views;
  r.metrics["query_views_undescribed"] = o.query_views - o.counts.described;
  r.targets = {{"self_retrieval_distance0", 1.0}, {"unseen_same_instance_top3", 0.95}};
  r.met = r.metrics["self_retrieval_distance0"].get<double>() >= 1.0 &&
          r.metrics["unseen_same_instance_top3"].get<double>() >= 0.95;
}

nlohmann::json top_k_curve(const RetrievalCounts& counts) {
  nlohmann::json curve = nlohmann::json::array();
  for (std::size_t k = 1; k <= kMaxRank; ++k)
    curve.push_back(
        {{"k", k}, {"same_instance", counts.instance_top(k)}, {"same_class", counts.class_top(k)}});
  return curve;
}

nlohmann::json diagnosis_json(const MissDiagnosis& d) {
  const double n_cmp = compared_views(d);
  return {{"validation_views_compared", d.compared},
          {"noisy_view_nearer_its_clean_twin_than_any_other_instance", double(d.twin_wins) / n_cmp},
          {"noisy_view_nearer_its_instance_at_another_azimuth_than_any_other_instance",
           double(d.neighbour_wins) / n_cmp},
          {"median_chi_square_twin_over_other_instance", median(d.twin_ratio)},
          {"median_chi_square_other_azimuth_over_other_instance", median(d.neighbour_ratio)}};
}

nlohmann::json protocol_json(const RetrievalOutcome& o) {
  const RetrievalProtocol& p = o.protocol;
  return {
      {"instances",
       std::to_string(p.per_class) + " per class (chair, table, bookshelf), seeds 0.."},
      {"database_azimuths_deg", p.database_az},
      {"validation_azimuths_deg", p.validation_az},
      {"query_azimuths_deg", p.query_az},
      {"distances", {1.0, 2.0, 3.5}},
      {"database_noise", "none"},
      {"validation_noise", "kinect, spec seed + 2; each view's azimuth left out of the database"},
      {"query_noise", "kinect, spec seed + 1"},
      {"descriptor", o.descriptor},
      {"search", "FLANN KDTreeSingleIndex, chi-square, unlimited checks (exact)"},
      {"retrieval", options_text(o.chosen)},
      {"specs", {"database.yaml", "validation.yaml", "queries.yaml"}}};
}

nlohmann::json details_json(const RetrievalOutcome& o) {
  return {{"top_k", top_k_curve(o.counts)},
          {"self_retrieval_failures", o.self.failures},
          {"descriptor_chosen", o.descriptor},
          {"retrieval_chosen", options_json(o.chosen)},
          {"retrieval_candidates", o.candidates},
          {"diagnosis", diagnosis_json(o.diagnosis)},
          {"chi_square_alone",
           {{"unseen_same_instance_top3", o.plain.instance_top(3)},
            {"unseen_same_instance_top1", o.plain.instance_top(1)},
            {"unseen_same_class_top1", o.plain.class_top(1)},
            {"unseen_same_instance_top3_by_distance", o.plain.top3_by_distance()}}},
          {"protocol", protocol_json(o)}};
}

std::string markdown(const RetrievalOutcome& o, double self_first_share) {
  const RetrievalCounts &counts = o.counts, &plain = o.plain;
  const MissDiagnosis& d = o.diagnosis;
  const double n_cmp = compared_views(d);
  char buf[4096];
  std::snprintf(
      buf, sizeof buf,
      "VFH + chi-square nearest views on a FLANN kd-tree: %zu noise-free database views of %d "
      "instances per class; %zu query views of the same instances from azimuths half-way "
      "between the database's, with Kinect noise. Retrieval chosen on %zu validation views "
      "(database azimuths, other noise seeds, own azimuth left out; same instance in the top 3: "
      "%.1f%%): %s; descriptor: %s.\n\n"
      "| check | kinsim | chi-square alone (same descriptor) | target |\n|---|---|---|---|\n"
      "| training view: itself first (%.1f%%, %zu/%zu) or a bit-identical twin, distance "
      "0 | %zu | | all |\n"
      "| unseen view: same instance in the top 3 | %.1f%% | %.1f%% | >= 95%% |\n"
      "| unseen view: same instance first | %.1f%% | %.1f%% | |\n"
      "| unseen view: same class first | %.1f%% | %.1f%% | |\n\n"
      "Validation views (%zu compared): nearer their own noise-free twin than any other "
      "instance's view %.1f%%, nearer their instance at another azimuth %.1f%%.\n",
      o.database_views, o.protocol.per_class, o.query_views, o.validation_views,
      100 * o.validation_top3, options_text(o.chosen).c_str(), o.descriptor.c_str(),
      100 * self_first_share, o.self.first, o.database_views, o.self.exact,
      100 * counts.instance_top(3), 100 * plain.instance_top(3), 100 * counts.instance_top(1),
      100 * plain.instance_top(1), 100 * counts.class_top(1), 100 * plain.class_top(1), d.compared,
      100 * double(d.twin_wins) / n_cmp, 100 * double(d.neighbour_wins) / n_cmp);
  return buf;
}

std::string top_k_plot(const RetrievalCounts& counts) {
  PlotSeries inst{"same instance", {}, {}, "#1f77b4", true, false};
  PlotSeries cls{"same class", {}, {}, "#d62728", true, true};
  for (std::size_t k = 1; k <= kMaxRank; ++k) {
    inst.x.push_back(double(k));
    inst.y.push_back(counts.instance_top(k));
    cls.x.push_back(double(k));
    cls.y.push_back(counts.class_top(k));
  }
  Plot plot;
  plot.title = "retrieval: unseen views with a match among the k nearest";
  plot.x_label = "k";
  plot.y_label = "share of query views";
  plot.series = {inst, cls};
  return plot.svg();
}

}  // namespace

ExperimentResult retrieval_result(const RetrievalOutcome& o) {
  ExperimentResult r;
  add_metrics(o, r);
  r.details = details_json(o);
  r.markdown = markdown(o, r.metrics["self_retrieval_first"].get<double>());
  r.plots.push_back({"top_k.svg", top_k_plot(o.counts)});
  return r;
}

}  // namespace kinsim::harness
