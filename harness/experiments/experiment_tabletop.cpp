// `kinsim experiment tabletop` (KTH §5.2): CVFH recognition of household objects trained on
// rendered CAD views alone, tested on noisy sequences of a table seen by a slowly moving
// Kinect, with distractors and occlusion; single-frame decisions (method A) against decisions
// that must hold in 4 of 5 consecutive frames (method B).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "common/numbers.hpp"
#include "harness/experiments/experiment.hpp"
#include "harness/experiments/tabletop_rig.hpp"
#include "harness/pictures/svg_plot.hpp"
#include "procedural/parameter_draw.hpp"
#include "recognition/cvfh/cluster_cvfh.hpp"
#include "recognition/cvfh/cvfh_recognizer.hpp"
#include "recognition/cvfh/height_gate.hpp"
#include "recognition/segmentation/segmentation.hpp"
#include "recognition/temporal/temporal_validation.hpp"

namespace kinsim::harness {

namespace {

constexpr double kDeg = kPi / 180.0;
const std::vector<std::string> kClasses = {"mug", "bowl", "box", "can", "bottle"};
const std::vector<std::string> kDistractors = {"ball", "funnel", "ring"};

/// Training instances are seeds 1..n; test instances start here, so none is seen in training.
constexpr std::uint64_t kTestSeedBase = 1000;
/// View sphere of the CAD views: KTH renders its models all around and from above.
constexpr double kViewDistance = 1.1;  ///< m, about the table's distance in the test frames
const std::vector<double> kElevationsDeg = {20, 27.5, 35, 42.5, 50, 57.5, 65};
/// Noise seeds of the training views (view i of instance s: seed kTrainingNoiseSeed + s, frame
/// i); the test sequences draw theirs from the run's seed times 1000003.
constexpr std::uint64_t kTrainingNoiseSeed = 0x7472u;

/// Where the scenarios stand objects on the table (before their jitter), and how many
/// held-out views of each training instance calibrate the rejection distances.
const std::vector<Eigen::Vector2d> kTableSpots = {{-0.17, -0.3}, {0.17, 0.0},   {-0.17, 0.3},
                                                  {0.17, -0.42}, {0.12, 0.23},  {0.17, 0.42},
                                                  {-0.12, -0.3}, {0.12, -0.23}, {-0.12, 0.3}};
constexpr int kHeldOutViews = 9;

recognition::SegmentationOptions table_segmentation(int threads) {
  recognition::SegmentationOptions o;
  o.objects_on_plane = true;
  // 1 cm: the table's noise at 1.1 m is about 3 mm (sigma) plus a 3 mm disparity step; what
  // it cuts off each object's foot the training views drop too.
  o.plane_distance = 0.01;
  o.min_cluster_size = 40;
  o.threads = threads;
  return o;
}

struct Training {
  recognition::CvfhRecognizer recognizer;
  /// One recognizer per class (its views only): how far a test cluster lies from its own
  /// class, beside how far from the nearest view of any class.
  std::map<std::string, recognition::CvfhRecognizer> by_class;
  std::size_t views = 0, signatures = 0;
  std::vector<double> held_out_distances;  ///< nearest distances of noisy held-out views
  std::map<std::string, std::vector<double>> held_out_by_class;
  /// How high each class's clusters reach above the table, and whether the recognizer checks
  /// its candidates by it (chosen on the held-out views: see train).
  recognition::HeightGate gate;
  bool gated = false;
  double held_out_accuracy_plain = 0, held_out_accuracy_gated = 0;
  /// m: the farthest apart two clusters of one object lay in a training view (its pieces):
  /// method B's tracks join clusters that near into one object.
  double piece_spread = 0;
};

/// The nearest training view of a cluster `height` m high among the classes `gate` admits
/// (all classes without a gate; `excluded`: an instance the gate leaves out), each class
/// searched exactly in its own recognizer; equal distances go to the class listed first. The
/// label is the class when within its rejection distance, else "unknown".
struct AdmittedMatch {
  std::string label = "unknown";
  std::string nearest_class;  ///< empty when no class was admitted
  double distance = std::numeric_limits<double>::infinity();
};
AdmittedMatch nearest_admitted(const std::map<std::string, recognition::CvfhRecognizer>& by_class,
                               const recognition::HeightGate* gate, double height, int excluded,
                               const std::vector<core::VfhSignature>& signatures,
                               const recognition::CvfhRecognizer* thresholds) {
  AdmittedMatch best;
  for (const std::string& cls : kClasses) {
    if (gate && !gate->admits(cls, height, excluded)) continue;
    const auto it = by_class.find(cls);
    if (it == by_class.end()) continue;
    const double d = it->second.match(signatures).distance;
    if (d < best.distance) best.distance = d, best.nearest_class = cls;
  }
  if (!best.nearest_class.empty() &&
      (!thresholds || best.distance <= thresholds->reject_distance(best.nearest_class)))
    best.label = best.nearest_class;
  return best;
}

/// m: the top of cluster `indices` above the segmentation's table plane; NaN without a plane.
double cluster_height(const core::OrganizedCloud& cloud, const recognition::Segmentation& seg,
                      const std::vector<std::uint32_t>& indices) {
  if (!seg.plane) return std::numeric_limits<double>::quiet_NaN();
  std::vector<Eigen::Vector3f> points;
  points.reserve(indices.size());
  for (const std::uint32_t px : indices) points.push_back(cloud.points[px]);
  return recognition::height_above_plane(points, *seg.plane);
}

Training train(int instances, int azimuth_step_deg, int threads, bool progress) {
  Training t;
  std::vector<recognition::CvfhView> views;
  recognition::ClusterCvfhOptions cvfh;
  cvfh.threads = threads;
  struct HeldOut {
    std::string label;
    int instance = 0;
    std::vector<core::VfhSignature> signatures;
    double height = 0;
  };
  std::vector<HeldOut> held_out;
  std::vector<double> view_heights;  ///< per view, its cluster's top above the table
  for (const std::string& cls : kClasses)
    for (int s = 1; s <= instances; ++s) {
      // The CAD views: the instance alone on the table, seen from the view sphere through the
      // sensor (its noise included) and segmented as the test frames are. Every cluster that is
      // mostly the object is a view: the Kinect's noise eats the thin rims of open vessels, so a
      // mug or a bowl comes apart into its front wall and its inside, in training as in testing.
      TableRig alone({TableItem{cls, std::uint64_t(s), Eigen::Vector2d::Zero(), 0.0}}, threads,
                     SensorModel::kinect_vga());
      int n = 0;
      for (const double el : kElevationsDeg)
        for (int az = 0; az < 360; az += azimuth_step_deg, ++n) {
          const Frame& f = alone.render(n, az * kDeg, el * kDeg, kViewDistance,
                                        kTrainingNoiseSeed + std::uint64_t(s));
          const core::OrganizedCloud cloud = organized_cloud(f);
          const recognition::Segmentation seg =
              recognition::segment_objects(cloud, table_segmentation(threads));
          std::vector<Eigen::Vector3f> pieces;
          for (const recognition::ObjectCluster& c : seg.clusters) {
            std::size_t own = 0;
            for (const std::uint32_t px : c.indices)
              own += f.instance_id[px] == alone.instance_of(0);
            if (2 * own < c.indices.size()) continue;
            for (const Eigen::Vector3f& p : pieces)
              t.piece_spread = std::max(t.piece_spread, double((p - c.centroid).norm()));
            pieces.push_back(c.centroid);
            recognition::CvfhView v;
            v.label = cls;
            v.instance = s;
            v.object_from_camera =
                (alone.item_pose(0).inverse() * f.world_from_camera).matrix().cast<float>();
            v.signatures = cluster_cvfh(cloud, c.indices, cvfh);
            if (v.signatures.empty()) continue;
            views.push_back(std::move(v));
            view_heights.push_back(cluster_height(cloud, seg, c.indices));
          }
        }
      // Held-out views of the training instance as the recognizer will meet objects: alone on
      // the table, at the places the scenarios put objects, turned, seen from the test camera's
      // range of azimuths, with the sensor's noise, segmented by the same pipeline. How far they
      // fall from the database sets the rejection distance without looking at any test object.
      for (int k = 0; k < kHeldOutViews; ++k) {
        const Eigen::Vector2d spot = kTableSpots[std::size_t(k) % kTableSpots.size()];
        TableRig table({TableItem{cls, std::uint64_t(s), spot, 40.0 * k * kDeg}}, threads,
                       SensorModel::kinect_vga());
        const double azimuth = (-30.0 + 60.0 * k / (kHeldOutViews - 1)) * kDeg;
        const Frame& f = table.render(k, azimuth, std::uint64_t(s) * 7919u);
        const core::OrganizedCloud cloud = organized_cloud(f);
        const recognition::Segmentation seg =
            recognition::segment_objects(cloud, table_segmentation(threads));
        // Every piece of the object, as in the training views: a test object's smaller piece
        // is matched too, and lies farther from the database than its larger one.
        for (const recognition::ObjectCluster& c : seg.clusters) {
          std::size_t own = 0;
          for (const std::uint32_t px : c.indices) own += f.instance_id[px] == table.instance_of(0);
          if (2 * own < c.indices.size()) continue;
          HeldOut h;
          h.label = cls;
          h.instance = s;
          h.signatures = cluster_cvfh(cloud, c.indices, cvfh);
          h.height = cluster_height(cloud, seg, c.indices);
          if (!h.signatures.empty()) held_out.push_back(std::move(h));
        }
      }
      if (progress) std::fprintf(stderr, "tabletop: trained %s %d\n", cls.c_str(), s);
    }
  t.views = views.size();
  for (const auto& v : views) t.signatures += v.signatures.size();
  // The height gate: each class's range from its training clusters, the margin from the
  // held-out views against the ranges of the other instances of their class.
  for (std::size_t v = 0; v < views.size(); ++v)
    t.gate.add(views[v].label, views[v].instance, view_heights[v]);
  std::vector<recognition::HeightGate::HeldOut> gate_held_out;
  for (const HeldOut& h : held_out) gate_held_out.push_back({h.label, h.instance, h.height});
  t.gate.choose_margin(gate_held_out);
  // Leave one instance out: each held-out view is matched against the views of the other
  // instances only, as a test object, never seen in training, will be; with and without the
  // height gate (its range then from the other instances too). The gate is kept when it names
  // more held-out views right; the rejection distances come from the chosen way's distances.
  std::vector<double> plain(held_out.size()), gated(held_out.size());
  int right_plain = 0, right_gated = 0;
  for (int s = 1; s <= instances; ++s) {
    std::map<std::string, recognition::CvfhRecognizer> without;
    for (const std::string& cls : kClasses) {
      std::vector<recognition::CvfhView> others;
      for (const auto& v : views)
        if (v.instance != s && v.label == cls) others.push_back(v);
      if (!others.empty()) without[cls].train(std::move(others));
    }
    for (std::size_t k = 0; k < held_out.size(); ++k) {
      const HeldOut& h = held_out[k];
      if (h.instance != s) continue;
      const AdmittedMatch p =
          nearest_admitted(without, nullptr, h.height, s, h.signatures, nullptr);
      const AdmittedMatch g =
          nearest_admitted(without, &t.gate, h.height, s, h.signatures, nullptr);
      plain[k] = p.distance, gated[k] = g.distance;
      right_plain += p.nearest_class == h.label;
      right_gated += g.nearest_class == h.label;
    }
  }
  t.gated = right_gated > right_plain;
  t.held_out_accuracy_plain = held_out.empty() ? 0 : double(right_plain) / double(held_out.size());
  t.held_out_accuracy_gated = held_out.empty() ? 0 : double(right_gated) / double(held_out.size());
  for (std::size_t k = 0; k < held_out.size(); ++k) {
    const double d = t.gated ? gated[k] : plain[k];
    t.held_out_distances.push_back(d);
    t.held_out_by_class[held_out[k].label].push_back(d);
  }
  for (const std::string& cls : kClasses) {
    std::vector<recognition::CvfhView> own;
    for (const auto& v : views)
      if (v.label == cls) own.push_back(v);
    t.by_class[cls].train(std::move(own));
  }
  t.recognizer.train(std::move(views));
  std::sort(t.held_out_distances.begin(), t.held_out_distances.end());
  for (auto& [label, d] : t.held_out_by_class) std::sort(d.begin(), d.end());
  return t;
}

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const std::size_t k =
      std::min(sorted.size() - 1, std::size_t(q * double(sorted.size() - 1) + 0.5));
  return sorted[k];
}

/// One scenario's table: which items stand where.
std::vector<TableItem> scenario_items(const std::string& scenario, std::uint64_t seed) {
  procedural::ParameterDraw d("tabletop " + scenario, seed);
  std::vector<TableItem> items;
  const auto known = [&] { return kClasses[std::size_t(d.integer(0, int(kClasses.size()) - 1))]; };
  const auto place = [&](const std::string& name, double x, double y) {
    TableItem it;
    it.name = name;
    it.seed = kTestSeedBase + seed * 100 + items.size();
    it.position = {x + d.uniform(-0.02, 0.02), y + d.uniform(-0.02, 0.02)};
    it.yaw = d.uniform(0, 2 * kPi);
    items.push_back(it);
  };
  if (scenario == "objects") {  // known objects apart, two rows
    for (const double y : {-0.3, 0.3}) place(known(), -0.17, y);
    for (const double y : {-0.42, 0.0, 0.42}) place(known(), 0.17, y);
  } else if (scenario == "distractors") {  // known objects among unknown ones
    place(known(), -0.17, -0.3);
    place(kDistractors[std::size_t(d.integer(0, 2))], -0.17, 0.3);
    place(known(), 0.17, -0.42);
    place(kDistractors[std::size_t(d.integer(0, 2))], 0.17, 0.0);
    place(known(), 0.17, 0.42);
  } else {  // occlusion: each back object partly behind a front one, 10 cm apart in depth
    for (const double y : {-0.3, 0.3}) {
      place(known(), -0.12, y);
      place(known(), 0.12, y + (y < 0 ? 0.07 : -0.07));
    }
  }
  return items;
}

bool is_known(const std::string& name) {
  return std::find(kClasses.begin(), kClasses.end(), name) != kClasses.end();
}

/// What one test cluster of a known object looked like to the recognizer.
struct ClusterStat {
  std::size_t points = 0;
  double share_of_visible = 0;  ///< the cluster's pixels of its object / the object's visible
  double purity = 0;            ///< share of the cluster's pixels from its object
  double nearest = 0;           ///< L1 to the nearest training view of any class
  double own_class = 0;         ///< L1 to the nearest training view of its own class
  double height = 0;            ///< m, its top above the table
};

struct Tally {
  std::map<std::string, std::vector<ClusterStat>> clusters;  ///< per true class
  int frames = 0;
  int present = 0, correct_a = 0, correct_b = 0;
  int fp_a = 0, fp_b = 0;
  std::map<std::string, std::pair<int, int>> per_class;  ///< class -> (correct B, present)
  /// Single-frame decisions: what each cluster shows ("background" for table, wall or
  /// fragments) -> what method A called it.
  std::map<std::string, std::map<std::string, int>> confusion_a;
  void add(const Tally& o) {
    for (const auto& [c, v] : o.clusters) clusters[c].insert(clusters[c].end(), v.begin(), v.end());
    for (const auto& [truth, row] : o.confusion_a)
      for (const auto& [label, n] : row) confusion_a[truth][label] += n;
    frames += o.frames, present += o.present, correct_a += o.correct_a;
    correct_b += o.correct_b, fp_a += o.fp_a, fp_b += o.fp_b;
    for (const auto& [c, v] : o.per_class) {
      per_class[c].first += v.first;
      per_class[c].second += v.second;
    }
  }
  double rate_a() const { return present ? double(correct_a) / present : 0; }
  double rate_b() const { return present ? double(correct_b) / present : 0; }
  double fpf_a() const { return frames ? double(fp_a) / frames : 0; }
  double fpf_b() const { return frames ? double(fp_b) / frames : 0; }
};

/// One sequence: the camera sweeps `sweep` rad around the table over `frames` frames. Both
/// methods are scored on the frames with a full window behind them (from the window's last
/// frame on), so they answer for the same frames. How a frame is counted (KTH §5.2: method B
/// accepts a recognition only when it held in at least 4 of the last 5 frames):
/// - an object present (at least min_cluster_size pixels of it visible) is recognized by A when
///   one of this frame's clusters that is mostly the object carries its class, by B when one of
///   them belongs to a track whose class held in 4 of its last 5 frames (this one included);
/// - B reports nothing for an object without a cluster this frame, nor for a track younger
///   than 4 frames, nor keeps a label once it no longer holds 4 of 5: the object then counts
///   as missed (no label carried over from earlier frames);
/// - every cluster with a wrong accepted class is a false positive (the table's or wall's
///   fragments, a distractor, another object's class).
Tally run_sequence(const std::string& scenario, std::uint64_t seed, int frames,
                   const Training& training, int threads) {
  const recognition::CvfhRecognizer& recognizer = training.recognizer;
  const std::vector<TableItem> items = scenario_items(scenario, seed);
  TableRig rig(items, threads, SensorModel::kinect_vga());
  procedural::ParameterDraw d("tabletop camera " + scenario, seed);
  const double start = d.uniform(-25, 25) * kDeg, step = d.uniform(0.8, 1.5) * kDeg;
  const double direction = d.chance(0.5) ? 1.0 : -1.0;
  recognition::TemporalOptions temporal;
  temporal.merge_radius = float(training.piece_spread);
  recognition::TemporalValidator validator(temporal);
  recognition::ClusterCvfhOptions cvfh;
  cvfh.threads = threads;
  const recognition::SegmentationOptions seg = table_segmentation(threads);
  const int min_visible = seg.min_cluster_size;
  Tally t;
  for (int i = 0; i < frames; ++i) {
    const Frame& f = rig.render(i, start + direction * step * i, seed * 1000003u);
    const core::OrganizedCloud cloud = organized_cloud(f);
    const recognition::Segmentation s = recognition::segment_objects(cloud, seg);
    std::vector<recognition::Observation> obs;
    std::vector<int> truth;  ///< item index each cluster mostly shows; -1: none
    std::vector<ClusterStat> stats;
    for (const recognition::ObjectCluster& c : s.clusters) {
      std::map<int, int> counts;
      for (const std::uint32_t px : c.indices) ++counts[f.instance_id[px]];
      int best = 0, n = 0;
      for (const auto& [id, k] : counts)
        if (k > n) best = id, n = k;
      const int item = best - int(rig.instance_of(0));
      truth.push_back(item >= 0 && item < int(items.size()) ? item : -1);
      const std::vector<core::VfhSignature> signatures = cluster_cvfh(cloud, c.indices, cvfh);
      const double height = cluster_height(cloud, s, c.indices);
      const AdmittedMatch m =
          nearest_admitted(training.by_class, training.gated ? &training.gate : nullptr, height, -1,
                           signatures, &recognizer);
      recognition::Observation o;
      o.centroid = c.centroid;
      o.label = m.label;
      o.distance = m.distance;
      obs.push_back(o);
      ClusterStat st;
      st.points = c.indices.size();
      st.purity = double(n) / double(c.indices.size());
      st.share_of_visible = n;  // divided by the object's visible pixels below
      st.nearest = m.distance;
      st.height = height;
      const int k = truth.back();
      if (k >= 0 && is_known(items[std::size_t(k)].name))
        st.own_class = training.by_class.at(items[std::size_t(k)].name).match(signatures).distance;
      stats.push_back(st);
    }
    const std::vector<recognition::TrackedDecision> b = validator.update(obs);
    if (i < 4) continue;  // method B has no full window yet
    ++t.frames;
    std::vector<int> visible(items.size(), 0);
    for (std::size_t px = 0; px < f.size(); ++px) {
      const int item = int(f.instance_id[px]) - int(rig.instance_of(0));
      if (item >= 0 && item < int(items.size()) && f.points[px].allFinite())
        ++visible[std::size_t(item)];
    }
    std::vector<char> hit_a(items.size(), 0), hit_b(items.size(), 0);
    for (std::size_t k = 0; k < obs.size(); ++k) {
      const std::string truth_label = truth[k] >= 0 ? items[std::size_t(truth[k])].name : "";
      ++t.confusion_a[truth_label.empty() ? "background" : truth_label][obs[k].label];
      if (truth[k] >= 0 && is_known(truth_label)) {
        ClusterStat st = stats[k];
        st.share_of_visible /= std::max(1, visible[std::size_t(truth[k])]);
        t.clusters[truth_label].push_back(st);
      }
      if (obs[k].label != "unknown") {
        if (obs[k].label == truth_label)
          hit_a[std::size_t(truth[k])] = 1;
        else
          ++t.fp_a;
      }
      if (b[k].accepted) {
        if (b[k].label == truth_label)
          hit_b[std::size_t(truth[k])] = 1;
        else
          ++t.fp_b;
      }
    }
    for (std::size_t k = 0; k < items.size(); ++k) {
      if (!is_known(items[k].name) || visible[k] < min_visible) continue;
      ++t.present;
      t.correct_a += hit_a[k];
      t.correct_b += hit_b[k];
      auto& pc = t.per_class[items[k].name];
      pc.first += hit_b[k];
      pc.second += 1;
    }
  }
  return t;
}

std::string fixed(double v, int digits = 3) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

ExperimentResult run_tabletop_experiment(const ExperimentOptions& options) {
  ExperimentResult r;
  r.name = "tabletop";
  const int instances = options.full ? 5 : 3;
  const int azimuth_step = options.full ? 20 : 30;
  const int sequences = options.full ? 5 : 2;
  const int frames = options.full ? 20 : 12;
  Training t = train(instances, azimuth_step, options.threads, options.progress);
  // The rejection distances: per class, the 95th percentile of its held-out views' nearest
  // distances, so about 1 in 20 noisy views of a known object is rejected in a single frame.
  const double reject = percentile(t.held_out_distances, 0.95);
  t.recognizer.set_reject_distance(reject);
  nlohmann::json class_reject = nlohmann::json::object();
  for (const auto& [label, d] : t.held_out_by_class) {
    t.recognizer.set_reject_distance(label, percentile(d, 0.95));
    class_reject[label] = percentile(d, 0.95);
  }

  const std::vector<std::string> scenarios = {"objects", "distractors", "occlusion"};
  Tally all;
  nlohmann::json per_scenario = nlohmann::json::object();
  r.markdown =
      "CVFH (corrected mode, percent bins, 5 mm voxel grid) nearest neighbour, L1 on a FLANN "
      "kd-tree, trained on CAD views of " +
      std::to_string(instances) +
      " instances per class, each alone on the table, seen through the Kinect (VGA, its noise) "
      "from a view sphere and segmented as the test frames are; tested on unseen instances, "
      "VGA with Kinect noise, camera circling the table by about 1 deg a frame.\n\n"
      "| scenario | frames | objects | rate A | rate B | FP/frame A | FP/frame B |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const std::string& sc : scenarios) {
    Tally s;
    for (int q = 0; q < sequences; ++q)
      s.add(run_sequence(sc, options.seed + std::uint64_t(q), frames, t, options.threads));
    if (options.progress)
      std::fprintf(stderr, "tabletop: %s rate A %.3f B %.3f, FP/frame A %.3f B %.3f\n", sc.c_str(),
                   s.rate_a(), s.rate_b(), s.fpf_a(), s.fpf_b());
    per_scenario[sc] = {{"frames", s.frames},
                        {"objects_present", s.present},
                        {"recognition_rate_a", s.rate_a()},
                        {"recognition_rate_b", s.rate_b()},
                        {"false_positives_per_frame_a", s.fpf_a()},
                        {"false_positives_per_frame_b", s.fpf_b()}};
    r.markdown += "| " + sc + " | " + std::to_string(s.frames) + " | " + std::to_string(s.present) +
                  " | " + fixed(s.rate_a()) + " | " + fixed(s.rate_b()) + " | " + fixed(s.fpf_a()) +
                  " | " + fixed(s.fpf_b()) + " |\n";
    all.add(s);
  }
  nlohmann::json per_class = nlohmann::json::object();
  for (const auto& [c, v] : all.per_class)
    per_class[c] = v.second ? double(v.first) / v.second : 0.0;
  r.metrics = {{"recognition_rate_a", all.rate_a()},
               {"recognition_rate_b", all.rate_b()},
               {"false_positives_per_frame_a", all.fpf_a()},
               {"false_positives_per_frame_b", all.fpf_b()},
               {"per_class_accuracy", per_class},
               {"scenarios", per_scenario}};
  r.targets = {{"recognition_rate_b", 0.9},
               {"false_positives_per_frame_b", "fewer than method A (or both 0)"}};
  const bool fewer = all.fp_b < all.fp_a || (all.fp_a == 0 && all.fp_b == 0);
  r.met = all.rate_b() >= 0.9 && fewer;
  r.markdown += "| all | " + std::to_string(all.frames) + " | " + std::to_string(all.present) +
                " | " + fixed(all.rate_a()) + " | " + fixed(all.rate_b()) + " | " +
                fixed(all.fpf_a()) + " | " + fixed(all.fpf_b()) + " |\n\n" +
                "Targets: recognition rate >= 0.9 with method B, fewer false positives per "
                "frame with B than with A. KTH reports method B removing most single-frame "
                "false positives.\n";
  r.details = {{"resolution", "VGA"},
               {"view_elevations_deg", kElevationsDeg},
               {"view_azimuth_step_deg", azimuth_step},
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
               {"classes", kClasses},
               {"distractors", kDistractors},
               {"sequences_per_scenario", sequences},
               {"frames_per_sequence", frames},
               {"scored_from_frame", 4},
               {"confusion_a", all.confusion_a}};
  // Per true class, medians over the test clusters of known objects: what the errors come from.
  nlohmann::json cluster_stats = nlohmann::json::object();
  for (auto& [c, v] : all.clusters) {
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
    cluster_stats[c] = {
        {"clusters", v.size()},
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
  r.details["test_clusters"] = cluster_stats;
  Plot plot;
  plot.title = "Tabletop recognition: method A vs B";
  plot.x_label = "scenario (0 objects, 1 distractors, 2 occlusion)";
  plot.y_label = "recognition rate";
  PlotSeries a{"method A", {}, {}, "#1f77b4", false}, b{"method B", {}, {}, "#d62728", false};
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    a.x.push_back(double(k)), b.x.push_back(double(k));
    a.y.push_back(per_scenario[scenarios[k]]["recognition_rate_a"].get<double>());
    b.y.push_back(per_scenario[scenarios[k]]["recognition_rate_b"].get<double>());
  }
  plot.series = {a, b};
  r.plots.emplace_back("recognition_rate.svg", plot.svg());
  return r;
}

}  // namespace kinsim::harness
