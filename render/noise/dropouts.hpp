#pragma once
/// Where a Kinect returns no depth although the projector lights the surface: outside its
/// range, at grazing incidence, and where the correlation window straddles a depth jump or a
/// hole, so that the pattern inside it matches no single disparity (the 9x9 window test of
/// BlenSor and of Handa et al.'s simkinect).

#include <cstdint>
#include <vector>

#include "render/frame/frame.hpp"
#include "render/noise/counter_rng.hpp"
#include "render/sensor/noise_config.hpp"
#include "render/noise/noise_geometry.hpp"

namespace kinsim {

class Dropouts {
 public:
  explicit Dropouts(DropoutConfig config);

  bool enabled() const { return config_.enabled; }

  /// Prepares the correlation window test for the frame: links between neighbours, and where
  /// windows can fail. Reads the geometry the matcher sees — frame.points (the sampled hits, NaN
  /// in shadows) and frame.normals — not the depth noise. Not thread-safe: keeps its buffers.
  void prepare_window_test(const Frame& frame, const MatchingScale& matching, int threads) const;
  /// failed[u] = 1 where the window around pixel (u, v) fails, for the prepared frame; safe to
  /// call for different rows at once.
  void window_failures_in_row(int v, std::uint8_t* failed) const;

  /// Half-width of the correlation window in pixels of a stream `factor` times coarser than
  /// the matching resolution; 0 when the window test is off.
  int window_radius(double factor) const;

  /// Probability of no return at incidence theta (rad).
  double grazing_probability(double theta) const;

  /// Whether grazing_lost() can be true at this cos theta: only within the ramp and beyond.
  bool may_graze(float cos_theta) const { return cos_theta < grazing_from_; }
  /// The cos theta below which may_graze() holds.
  float grazing_from() const { return grazing_from_; }

  /// Whether the pixel's return is lost to grazing incidence (cos theta given).
  bool grazing_lost(float cos_theta, const CounterRng& rng, std::size_t pixel) const {
    if (!may_graze(cos_theta)) return false;  // the common case: no acos
    const double p = grazing_probability(std::acos(double(cos_theta)));
    return p >= 1.0 || rng.uniform(pixel, NoiseStream::kGrazing) < p;
  }

  /// Whether a reported depth falls outside the sensor's range.
  bool out_of_range(float z, const SensorModel& s) const {
    return config_.range && outside(z, float(s.min_range), float(s.max_range));
  }
  static bool outside(float z, float min_range, float max_range) {
    return !(z >= min_range && z <= max_range);
  }
  bool range_test() const { return config_.range; }

 private:
  /// Whether enough of the window around valid pixel (u, v) is joined to it to match.
  bool window_matches(int u, int v) const;

  DropoutConfig config_;
  float grazing_from_;  ///< cos of the angle where the grazing ramp starts; -1 when off
  mutable int width_ = 0, height_ = 0, radius_ = 0, words_ = 0;  ///< of the prepared frame
  /// Bit rows, 64 pixels a word: valid; joined to the right neighbour; joined to the one
  /// below; within the radius of a rough pixel along the row.
  mutable std::vector<std::uint64_t> valid_, right_, down_, near_rough_;
};

}  // namespace kinsim
