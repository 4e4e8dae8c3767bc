#pragma once
/// `kinsim experiment tabletop`'s test sequences: a scenario's table, the camera sweeping
/// around it, and each frame's decisions tallied for method A (single frame) and method B
/// (held in 4 of the last 5 frames).

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "harness/experiments/tabletop/tabletop_rig.hpp"
#include "harness/experiments/tabletop/tabletop_training.hpp"

namespace kinsim::harness {

/// One scenario's table ("objects", "distractors" or "occlusion"): which items stand where.
std::vector<TableItem> scenario_items(const std::string& scenario, std::uint64_t seed);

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
                   const Training& training, int threads);

}  // namespace kinsim::harness
