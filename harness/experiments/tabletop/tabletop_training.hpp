#pragma once
/// `kinsim experiment tabletop`'s training: CVFH views of each training instance alone on the
/// table, held-out views that set the rejection distances, and the height gate.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "recognition/cvfh/cvfh_recognizer.hpp"
#include "recognition/cvfh/height_gate.hpp"

namespace kinsim::harness {

/// View sphere of the CAD views: KTH renders its models all around and from above.
constexpr double kViewDistance = 1.1;  ///< m, about the table's distance in the test frames
const std::vector<double>& view_elevations_deg();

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

/// Trains on `instances` instances per class (seeds 1..n), seen every `azimuth_step_deg`
/// degrees at each elevation.
Training train(int instances, int azimuth_step_deg, int threads, bool progress);

}  // namespace kinsim::harness
