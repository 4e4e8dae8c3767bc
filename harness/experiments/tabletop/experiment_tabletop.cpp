// `kinsim experiment tabletop` (KTH §5.2): CVFH recognition of household objects trained on
// rendered CAD views alone, tested on noisy sequences of a table seen by a slowly moving
// Kinect, with distractors and occlusion; single-frame decisions (method A) against decisions
// that must hold in 4 of 5 consecutive frames (method B).
#include <algorithm>
#include <cstdio>

#include "common/numbers.hpp"
#include "harness/experiments/experiment.hpp"
#include "harness/experiments/tabletop/tabletop_matching.hpp"
#include "harness/experiments/tabletop/tabletop_sequence.hpp"
#include "harness/experiments/tabletop/tabletop_training.hpp"
#include "harness/pictures/svg_plot.hpp"

namespace kinsim::harness {

namespace {

const std::vector<std::string> kScenarios = {"objects", "distractors", "occlusion"};

/// The run's size: the default subset or the whole protocol.
struct TabletopProtocol {
  int instances, azimuth_step, sequences, frames;
};

TabletopProtocol tabletop_protocol(const ExperimentOptions& options) {
  if (options.full) return {5, 20, 5, 20};
  return {3, 30, 2, 12};
}

/// The rejection distances: per class, the 95th percentile of its held-out views' nearest
/// distances, so about 1 in 20 noisy views of a known object is rejected in a single frame.
/// Returns the overall one; `per_class` gets each class's.
double set_reject_distances(Training& t, nlohmann::json& per_class) {
  const double reject = percentile(t.held_out_distances, 0.95);
  t.recognizer.set_reject_distance(reject);
  per_class = nlohmann::json::object();
  for (const auto& [label, d] : t.held_out_by_class) {
    t.recognizer.set_reject_distance(label, percentile(d, 0.95));
    per_class[label] = percentile(d, 0.95);
  }
  return reject;
}

std::string table_row(const std::string& name, const Tally& s) {
  return "| " + name + " | " + std::to_string(s.frames) + " | " + std::to_string(s.present) +
         " | " + fixed(s.rate_a(), 3) + " | " + fixed(s.rate_b(), 3) + " | " + fixed(s.fpf_a(), 3) +
         " | " + fixed(s.fpf_b(), 3) + " |\n";
}

/// Every scenario's sequences: their tallies summed into `all`, one JSON record and one
/// table row each.
struct ScenarioScores {
  Tally all;
  nlohmann::json per_scenario = nlohmann::json::object();
  std::string rows;
};

ScenarioScores run_scenarios(const ExperimentOptions& options, const TabletopProtocol& p,
                             const Training& t) {
  ScenarioScores out;
  for (const std::string& sc : kScenarios) {
    Tally s;
    for (int q = 0; q < p.sequences; ++q)
      s.add(run_sequence(sc, options.seed + std::uint64_t(q), p.frames, t, options.threads));
    if (options.progress)
      std::fprintf(stderr, "tabletop: %s rate A %.3f B %.3f, FP/frame A %.3f B %.3f\n", sc.c_str(),
                   s.rate_a(), s.rate_b(), s.fpf_a(), s.fpf_b());
    out.per_scenario[sc] = {{"frames", s.frames},
                            {"objects_present", s.present},
                            {"recognition_rate_a", s.rate_a()},
                            {"recognition_rate_b", s.rate_b()},
                            {"false_positives_per_frame_a", s.fpf_a()},
                            {"false_positives_per_frame_b", s.fpf_b()}};
    out.rows += table_row(sc, s);
    out.all.add(s);
  }
  return out;
}

void add_metrics(const ScenarioScores& scores, ExperimentResult& r) {
  const Tally& all = scores.all;
  nlohmann::json per_class = nlohmann::json::object();
  for (const auto& [c, v] : all.per_class)
    per_class[c] = v.second ? double(v.first) / v.second : 0.0;
  r.metrics = {{"recognition_rate_a", all.rate_a()},
               {"recognition_rate_b", all.rate_b()},
               {"false_positives_per_frame_a", all.fpf_a()},
               {"false_positives_per_frame_b", all.fpf_b()},
               {"per_class_accuracy", per_class},
               {"scenarios", scores.per_scenario}};
  r.targets = {{"recognition_rate_b", 0.9},
               {"false_positives_per_frame_b", "fewer than method A (or both 0)"}};
  const bool fewer = all.fp_b < all.fp_a || (all.fp_a == 0 && all.fp_b == 0);
  r.met = all.rate_b() >= 0.9 && fewer;
}

std::string markdown(const TabletopProtocol& p, const ScenarioScores& scores) {
  return "CVFH (corrected mode, percent bins, 5 mm voxel grid) nearest neighbour, L1 on a FLANN "
         "kd-tree, trained on CAD views of " +
         std::to_string(p.instances) +
         " instances per class, each alone on the table, seen through the Kinect (VGA, its "
         "noise) from a view sphere and segmented as the test frames are; tested on unseen "
         "instances, VGA with Kinect noise, camera circling the table by about 1 deg a frame.\n\n"
         "| scenario | frames | objects | rate A | rate B | FP/frame A | FP/frame B |\n"
         "|---|---|---|---|---|---|---|\n" +
         scores.rows + table_row("all", scores.all) +
         "\nTargets: recognition rate >= 0.9 with method B, fewer false positives per "
         "frame with B than with A. KTH reports method B removing most single-frame "
         "false positives.\n";
}

nlohmann::json details_json(const TabletopProtocol& p, const Training& t, double reject,
                            const nlohmann::json& class_reject, const Tally& all) {
  return {{"resolution", "VGA"},
          {"view_elevations_deg", view_elevations_deg()},
          {"view_azimuth_step_deg", p.azimuth_step},
          {"training_views", t.views},
          {"training_signatures", t.signatures},
          {"reject_distance_l1", reject},
          {"reject_distance_l1_per_class", class_reject},
          {"held_out_views", t.held_out_distances.size()},
          {"piece_merge_radius_m", t.piece_spread},
          {"height_gate",
           {{"chosen", t.gated},
            {"margin_m", t.gate.margin()},
            {"held_out_accuracy_without", t.held_out_accuracy_plain},
            {"held_out_accuracy_with", t.held_out_accuracy_gated}}},
          {"classes", tabletop_classes()},
          {"distractors", tabletop_distractors()},
          {"sequences_per_scenario", p.sequences},
          {"frames_per_sequence", p.frames},
          {"scored_from_frame", 4},
          {"confusion_a", all.confusion_a}};
}

/// Per true class, medians over the test clusters of known objects: what the errors come from.
nlohmann::json cluster_stats(const Tally& all, const Training& t) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& entry : all.clusters) {
    // Named references, not a structured binding: C++17 lambdas cannot capture those.
    const auto& c = entry.first;
    const auto& v = entry.second;
    const auto median = [&](auto field) {
      std::vector<double> x;
      for (const ClusterStat& st : v) x.push_back(double(field(st)));
      std::sort(x.begin(), x.end());
      return percentile(x, 0.5);
    };
    int merged = 0, rejected_own = 0;
    for (const ClusterStat& st : v) {
      merged += st.purity < 0.8;
      rejected_own += st.own_class > t.recognizer.reject_distance(c);
    }
    out[c] = {{"clusters", v.size()},
              {"median_points", median([](const ClusterStat& s) { return s.points; })},
              {"median_share_of_visible",
               median([](const ClusterStat& s) { return s.share_of_visible; })},
              {"merged", merged},
              {"median_nearest_l1", median([](const ClusterStat& s) { return s.nearest; })},
              {"median_own_class_l1", median([](const ClusterStat& s) { return s.own_class; })},
              {"median_height_m", median([](const ClusterStat& s) { return s.height; })},
              {"own_class_beyond_reject", rejected_own},
              {"reject_l1", t.recognizer.reject_distance(c)}};
  }
  return out;
}

std::string rate_plot(const nlohmann::json& per_scenario) {
  Plot plot;
  plot.title = "Tabletop recognition: method A vs B";
  plot.x_label = "scenario (0 objects, 1 distractors, 2 occlusion)";
  plot.y_label = "recognition rate";
  PlotSeries a{"method A", {}, {}, "#1f77b4", false}, b{"method B", {}, {}, "#d62728", false};
  for (std::size_t k = 0; k < kScenarios.size(); ++k) {
    a.x.push_back(double(k)), b.x.push_back(double(k));
    a.y.push_back(per_scenario[kScenarios[k]]["recognition_rate_a"].get<double>());
    b.y.push_back(per_scenario[kScenarios[k]]["recognition_rate_b"].get<double>());
  }
  plot.series = {a, b};
  return plot.svg();
}

}  // namespace

ExperimentResult run_tabletop_experiment(const ExperimentOptions& options) {
  ExperimentResult r;
  r.name = "tabletop";
  const TabletopProtocol p = tabletop_protocol(options);
  Training t = train(p.instances, p.azimuth_step, options.threads, options.progress);
  nlohmann::json class_reject;
  const double reject = set_reject_distances(t, class_reject);
  const ScenarioScores scores = run_scenarios(options, p, t);
  add_metrics(scores, r);
  r.markdown = markdown(p, scores);
  r.details = details_json(p, t, reject, class_reject, scores.all);
  r.details["test_clusters"] = cluster_stats(scores.all, t);
  r.plots.emplace_back("recognition_rate.svg", rate_plot(scores.per_scenario));
  return r;
}

}  // namespace kinsim::harness
