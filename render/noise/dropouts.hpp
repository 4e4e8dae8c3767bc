#pragma once
/// Where a Kinect returns no depth although the projector lights the surface: outside its
/// range, at grazing incidence, and where the correlation window straddles a depth jump or a
/// hole, so that the pattern inside it matches no single disparity (the 9x9 window test of
/// BlenSor and of Handa et al.'s simkinect).

#include <cstdint>
#include <vector>

#include "render/frame/frame.hpp"
#include "render/noise/counter_rng.hpp"
#include "render/noise/noise_config.hpp"
#include "render/noise/noise_geometry.hpp"

namespace kinsim {

class Dropouts {
 public:
  explicit Dropouts(DropoutConfig config) : config_(config) {}

  /// Probability of no return at incidence theta (rad).
  double grazing_probability(double theta) const;

  /// Invalidates frame.depth where a return is lost. The window and grazing tests read the
  /// geometry the matcher sees — frame.points (the sampled hits, NaN in shadows) and
  /// frame.normals — so they do not depend on the depth noise; the range test reads the
  /// final depth. Not thread-safe: keeps its buffers between calls.
  void apply(Frame& frame, const MatchingScale& matching, const CounterRng& rng,
             int threads) const;

  /// Half-width of the correlation window in pixels of a stream `factor` times coarser than
  /// the matching resolution.
  int window_radius(double factor) const;

 private:
  /// Fills inv_depth_, rough_ and counts_: where a window can fail at all.
  void find_rough(const Frame& frame, float tolerance, int radius, int threads) const;
  /// Whether the window around valid pixel (u, v) is consistent enough to match.
  bool window_matches(const Frame& frame, int u, int v, float tolerance, int radius) const;

  DropoutConfig config_;
  mutable std::vector<float> inv_depth_;       ///< 1 / z of the geometry, 0 where invalid
  mutable std::vector<std::uint8_t> rough_;    ///< invalid, or off a neighbour's surface
  mutable std::vector<std::uint16_t> counts_;  ///< rough pixels in each row window
};

}  // namespace kinsim
