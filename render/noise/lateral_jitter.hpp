#pragma once
/// Lateral noise of a structured-light sensor: each pixel's depth comes from a point a random
/// sub-pixel distance from its own ray (Handa et al. 2014, ICL-NUIM: sigma = 0.5 px).

#include <vector>

#include "render/cast/caster.hpp"
#include "render/frame/frame.hpp"
#include "render/noise/counter_rng.hpp"
#include "render/sensor/noise_config.hpp"
#include "render/noise/noise_geometry.hpp"

namespace kinsim {

class LateralJitter {
 public:
  LateralJitter(LateralJitterConfig config, int matching_width)
      : config_(config), matching_width_(matching_width) {}

  /// Replaces depth, points (the sampled hit in the optical frame, on the jittered ray) and
  /// normals (of the sampled surface) of the clean frame. gt_depth, labels and colours stay.
  /// Not thread-safe: keeps its buffers between calls.
  void apply(Frame& frame, const Caster& caster, const CounterRng& rng) const;

  /// The jitter sigma in pixels of a stream `width` px wide.
  double sigma_px(int width) const { return config_.sigma_px * width / matching_width_; }

 private:
  void draw_jitter(const Frame& frame, const CounterRng& rng, int threads) const;
  void resample(Frame& frame, const CounterRng& rng, int threads) const;

  LateralJitterConfig config_;
  int matching_width_;
  mutable std::vector<Eigen::Vector2f> jitter_;  ///< (du, dv) per pixel, for the recast
  mutable Frame sampled_;                        ///< the jittered frame, swapped in
};

}  // namespace kinsim
