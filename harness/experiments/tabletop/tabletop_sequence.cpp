#include "harness/experiments/tabletop/tabletop_sequence.hpp"

#include <algorithm>

#include "harness/experiments/tabletop/tabletop_matching.hpp"
#include "procedural/parameter_draw.hpp"
#include "recognition/cvfh/cluster_cvfh.hpp"
#include "recognition/temporal/temporal_validation.hpp"

namespace kinsim::harness {

namespace {

/// Training instances are seeds 1..n; test instances start here, so none is seen in training.
constexpr std::uint64_t kTestSeedBase = 1000;

}  // namespace

std::vector<TableItem> scenario_items(const std::string& scenario, std::uint64_t seed) {
  procedural::ParameterDraw d("tabletop " + scenario, seed);
  std::vector<TableItem> items;
  const std::vector<std::string>& classes = tabletop_classes();
  const auto known = [&] { return classes[std::size_t(d.integer(0, int(classes.size()) - 1))]; };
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
    place(tabletop_distractors()[std::size_t(d.integer(0, 2))], -0.17, 0.3);
    place(known(), 0.17, -0.42);
    place(tabletop_distractors()[std::size_t(d.integer(0, 2))], 0.17, 0.0);
    place(known(), 0.17, 0.42);
  } else {  // occlusion: each back object partly behind a front one, 10 cm apart in depth
    for (const double y : {-0.3, 0.3}) {
      place(known(), -0.12, y);
      place(known(), 0.12, y + (y < 0 ? 0.07 : -0.07));
    }
  }
  return items;
}

namespace {

/// One frame's clusters as the recognizer saw them.
struct FrameClusters {
  std::vector<recognition::Observation> obs;
  std::vector<int> truth;  ///< item index each cluster mostly shows; -1: none
  std::vector<ClusterStat> stats;
};

/// Each cluster of the frame: the item it mostly shows, its match among the classes the
/// training's gate admits, and what it looked like.
FrameClusters observe_clusters(const Frame& f, const core::OrganizedCloud& cloud,
                               const recognition::Segmentation& s, const TableRig& rig,
                               const std::vector<TableItem>& items, const Training& training,
                               int threads) {
  recognition::ClusterCvfhOptions cvfh;
  cvfh.threads = threads;
  FrameClusters out;
  for (const recognition::ObjectCluster& c : s.clusters) {
    std::map<int, int> counts;
    for (const std::uint32_t px : c.indices) ++counts[f.instance_id[px]];
    int best = 0, n = 0;
    for (const auto& [id, k] : counts)
      if (k > n) best = id, n = k;
    const int item = best - int(rig.instance_of(0));
    out.truth.push_back(item >= 0 && item < int(items.size()) ? item : -1);
    const std::vector<core::VfhSignature> signatures = cluster_cvfh(cloud, c.indices, cvfh);
    const double height = cluster_height(cloud, s, c.indices);
    const AdmittedMatch m =
        nearest_admitted(training.by_class, training.gated ? &training.gate : nullptr, height, -1,
                         signatures, &training.recognizer);
    recognition::Observation o;
    o.centroid = c.centroid;
    o.label = m.label;
    o.distance = m.distance;
    out.obs.push_back(o);
    ClusterStat st;
    st.points = c.indices.size();
    st.purity = double(n) / double(c.indices.size());
    st.share_of_visible = n;  // divided by the object's visible pixels in score_frame
    st.nearest = m.distance;
    st.height = height;
    const int k = out.truth.back();
    if (k >= 0 && is_known(items[std::size_t(k)].name))
      st.own_class = training.by_class.at(items[std::size_t(k)].name).match(signatures).distance;
    out.stats.push_back(st);
  }
  return out;
}

/// Per item, its pixels with a point in the frame.
std::vector<int> visible_pixels(const Frame& f, const TableRig& rig, std::size_t items) {
  std::vector<int> visible(items, 0);
  for (std::size_t px = 0; px < f.size(); ++px) {
    const int item = int(f.instance_id[px]) - int(rig.instance_of(0));
    if (item >= 0 && item < int(items) && f.points[px].allFinite()) ++visible[std::size_t(item)];
  }
  return visible;
}

/// One scored frame: method A's and B's decisions on its clusters, against the items shown.
void score_frame(const FrameClusters& fc, const std::vector<recognition::TrackedDecision>& b,
                 const std::vector<int>& visible, const std::vector<TableItem>& items,
                 int min_visible, Tally& t) {
  ++t.frames;
  std::vector<char> hit_a(items.size(), 0), hit_b(items.size(), 0);
  for (std::size_t k = 0; k < fc.obs.size(); ++k) {
    const int truth = fc.truth[k];
    const std::string truth_label = truth >= 0 ? items[std::size_t(truth)].name : "";
    ++t.confusion_a[truth_label.empty() ? "background" : truth_label][fc.obs[k].label];
    if (truth >= 0 && is_known(truth_label)) {
      ClusterStat st = fc.stats[k];
      st.share_of_visible /= std::max(1, visible[std::size_t(truth)]);
      t.clusters[truth_label].push_back(st);
    }
    if (fc.obs[k].label != "unknown") {
      if (fc.obs[k].label == truth_label)
        hit_a[std::size_t(truth)] = 1;
      else
        ++t.fp_a;
    }
    if (b[k].accepted) {
      if (b[k].label == truth_label)
        hit_b[std::size_t(truth)] = 1;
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

}  // namespace

Tally run_sequence(const std::string& scenario, std::uint64_t seed, int frames,
                   const Training& training, int threads) {
  const std::vector<TableItem> items = scenario_items(scenario, seed);
  TableRig rig(items, threads, SensorModel::kinect_vga());
  procedural::ParameterDraw d("tabletop camera " + scenario, seed);
  const double start = d.uniform(-25, 25) * kDeg, step = d.uniform(0.8, 1.5) * kDeg;
  const double direction = d.chance(0.5) ? 1.0 : -1.0;
  recognition::TemporalOptions temporal;
  temporal.merge_radius = float(training.piece_spread);
  recognition::TemporalValidator validator(temporal);
  const recognition::SegmentationOptions seg = table_segmentation(threads);
  Tally t;
  for (int i = 0; i < frames; ++i) {
    const Frame& f = rig.render(i, start + direction * step * i, seed * 1000003u);
    const core::OrganizedCloud cloud = organized_cloud(f);
    const recognition::Segmentation s = recognition::segment_objects(cloud, seg);
    const FrameClusters fc = observe_clusters(f, cloud, s, rig, items, training, threads);
    const std::vector<recognition::TrackedDecision> b = validator.update(fc.obs);
    if (i < 4) continue;  // method B has no full window yet
    score_frame(fc, b, visible_pixels(f, rig, items.size()), items, seg.min_cluster_size, t);
  }
  return t;
}

}  // namespace kinsim::harness
