#include "harness/experiments/tabletop/tabletop_training.hpp"

#include <algorithm>
#include <cstdio>

#include "harness/experiments/tabletop/tabletop_matching.hpp"
#include "harness/experiments/tabletop/tabletop_rig.hpp"
#include "recognition/cvfh/cluster_cvfh.hpp"

namespace kinsim::harness {

const std::vector<double>& view_elevations_deg() {
  static const std::vector<double> elevations = {20, 27.5, 35, 42.5, 50, 57.5, 65};
  return elevations;
}

namespace {

/// Noise seeds of the training views (view i of instance s: seed kTrainingNoiseSeed + s, frame
/// i); the test sequences draw theirs from the run's seed times 1000003.
constexpr std::uint64_t kTrainingNoiseSeed = 0x7472u;

/// Where the scenarios stand objects on the table (before their jitter), and how many
/// held-out views of each training instance calibrate the rejection distances.
const std::vector<Eigen::Vector2d> kTableSpots = {{-0.17, -0.3}, {0.17, 0.0},   {-0.17, 0.3},
                                                  {0.17, -0.42}, {0.12, 0.23},  {0.17, 0.42},
                                                  {-0.12, -0.3}, {0.12, -0.23}, {-0.12, 0.3}};
constexpr int kHeldOutViews = 9;

/// A held-out view of a training instance: its clusters' signatures and height.
struct HeldOut {
  std::string label;
  int instance = 0;
  std::vector<core::VfhSignature> signatures;
  double height = 0;
};

/// What the views of every training instance gave.
struct TrainingViews {
  std::vector<recognition::CvfhView> views;
  std::vector<double> view_heights;  ///< per view, its cluster's top above the table
  std::vector<HeldOut> held_out;
  double piece_spread = 0;
};

/// True when at least half of cluster `c`'s pixels show the rig's item 0.
bool mostly_the_object(const recognition::ObjectCluster& c, const Frame& f, const TableRig& rig) {
  std::size_t own = 0;
  for (const std::uint32_t px : c.indices) own += f.instance_id[px] == rig.instance_of(0);
  return 2 * own >= c.indices.size();
}

/// The CAD views: the instance alone on the table, seen from the view sphere through the
/// sensor (its noise included) and segmented as the test frames are. Every cluster that is
/// mostly the object is a view: the Kinect's noise eats the thin rims of open vessels, so a mug
/// or a bowl comes apart into its front wall and its inside, in training as in testing.
void add_cad_views(const std::string& cls, int s, int azimuth_step_deg, int threads,
                   TrainingViews& out) {
  recognition::ClusterCvfhOptions cvfh;
  cvfh.threads = threads;
  TableRig alone({TableItem{cls, std::uint64_t(s), Eigen::Vector2d::Zero(), 0.0}}, threads,
                 SensorModel::kinect_vga());
  int n = 0;
  for (const double el : view_elevations_deg())
    for (int az = 0; az < 360; az += azimuth_step_deg, ++n) {
      const Frame& f = alone.render(n, az * kDeg, el * kDeg, kViewDistance,
                                    kTrainingNoiseSeed + std::uint64_t(s));
      const core::OrganizedCloud cloud = organized_cloud(f);
      const recognition::Segmentation seg =
          recognition::segment_objects(cloud, table_segmentation(threads));
      std::vector<Eigen::Vector3f> pieces;
      for (const recognition::ObjectCluster& c : seg.clusters) {
        if (!mostly_the_object(c, f, alone)) continue;
        for (const Eigen::Vector3f& p : pieces)
          out.piece_spread = std::max(out.piece_spread, double((p - c.centroid).norm()));
        pieces.push_back(c.centroid);
        recognition::CvfhView v;
        v.label = cls;
        v.instance = s;
        v.object_from_camera =
            (alone.item_pose(0).inverse() * f.world_from_camera).matrix().cast<float>();
        v.signatures = cluster_cvfh(cloud, c.indices, cvfh);
        if (v.signatures.empty()) continue;
        out.views.push_back(std::move(v));
        out.view_heights.push_back(cluster_height(cloud, seg, c.indices));
      }
    }
}

/// Held-out views of the training instance as the recognizer will meet objects: alone on the
/// table, at the places the scenarios put objects, turned, seen from the test camera's range
/// of azimuths, with the sensor's noise, segmented by the same pipeline. How far they fall from
/// the database sets the rejection distance without looking at any test object. Every piece of
/// the object counts, as in the training views: a test object's smaller piece is matched too,
/// and lies farther from the database than its larger one.
void add_held_out_views(const std::string& cls, int s, int threads, TrainingViews& out) {
  recognition::ClusterCvfhOptions cvfh;
  cvfh.threads = threads;
  for (int k = 0; k < kHeldOutViews; ++k) {
    const Eigen::Vector2d spot = kTableSpots[std::size_t(k) % kTableSpots.size()];
    TableRig table({TableItem{cls, std::uint64_t(s), spot, 40.0 * k * kDeg}}, threads,
                   SensorModel::kinect_vga());
    const double azimuth = (-30.0 + 60.0 * k / (kHeldOutViews - 1)) * kDeg;
    const Frame& f = table.render(k, azimuth, std::uint64_t(s) * 7919u);
    const core::OrganizedCloud cloud = organized_cloud(f);
    const recognition::Segmentation seg =
        recognition::segment_objects(cloud, table_segmentation(threads));
    for (const recognition::ObjectCluster& c : seg.clusters) {
      if (!mostly_the_object(c, f, table)) continue;
      HeldOut h;
      h.label = cls;
      h.instance = s;
      h.signatures = cluster_cvfh(cloud, c.indices, cvfh);
      h.height = cluster_height(cloud, seg, c.indices);
      if (!h.signatures.empty()) out.held_out.push_back(std::move(h));
    }
  }
}

/// The height gate: each class's range from its training clusters, the margin from the
/// held-out views against the ranges of the other instances of their class.
void fit_height_gate(const TrainingViews& tv, recognition::HeightGate& gate) {
  for (std::size_t v = 0; v < tv.views.size(); ++v)
    gate.add(tv.views[v].label, tv.views[v].instance, tv.view_heights[v]);
  std::vector<recognition::HeightGate::HeldOut> gate_held_out;
  for (const HeldOut& h : tv.held_out) gate_held_out.push_back({h.label, h.instance, h.height});
  gate.choose_margin(gate_held_out);
}

/// Leave one instance out: each held-out view is matched against the views of the other
/// instances only, as a test object, never seen in training, will be; with and without the
/// height gate (its range then from the other instances too). The gate is kept when it names
/// more held-out views right; the rejection distances come from the chosen way's distances.
void choose_gate_and_distances(const TrainingViews& tv, int instances, Training& t) {
  const std::vector<HeldOut>& held_out = tv.held_out;
  std::vector<double> plain(held_out.size()), gated(held_out.size());
  int right_plain = 0, right_gated = 0;
  for (int s = 1; s <= instances; ++s) {
    std::map<std::string, recognition::CvfhRecognizer> without;
    for (const std::string& cls : tabletop_classes()) {
      std::vector<recognition::CvfhView> others;
      for (const auto& v : tv.views)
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
}

/// The recognizers: one per class, and one over every view.
void train_recognizers(std::vector<recognition::CvfhView> views, Training& t) {
  for (const std::string& cls : tabletop_classes()) {
    std::vector<recognition::CvfhView> own;
    for (const auto& v : views)
      if (v.label == cls) own.push_back(v);
    t.by_class[cls].train(std::move(own));
  }
  t.recognizer.train(std::move(views));
}

}  // namespace

Training train(int instances, int azimuth_step_deg, int threads, bool progress) {
  Training t;
  TrainingViews tv;
  for (const std::string& cls : tabletop_classes())
    for (int s = 1; s <= instances; ++s) {
      add_cad_views(cls, s, azimuth_step_deg, threads, tv);
      add_held_out_views(cls, s, threads, tv);
      if (progress) std::fprintf(stderr, "tabletop: trained %s %d\n", cls.c_str(), s);
    }
  t.piece_spread = tv.piece_spread;
  t.views = tv.views.size();
  for (const auto& v : tv.views) t.signatures += v.signatures.size();
  fit_height_gate(tv, t.gate);
  choose_gate_and_distances(tv, instances, t);
  train_recognizers(std::move(tv.views), t);
  std::sort(t.held_out_distances.begin(), t.held_out_distances.end());
  for (auto& [label, d] : t.held_out_by_class) std::sort(d.begin(), d.end());
  return t;
}

}  // namespace kinsim::harness
