#pragma once
/// The sensor noise model: stages applied in order to a clean ray-cast frame.

#include <cstdint>

#include "render/cast/caster.hpp"
#include "render/frame/frame.hpp"
#include "render/noise/noise_config.hpp"

namespace kinsim {

class NoiseModel {
 public:
  explicit NoiseModel(NoiseConfig config) : config_(config) {}

  /// Turns the clean frame (depth == gt_depth) into what the sensor reports: depth, points and
  /// normals change, gt_depth and the labels stay. `caster` is committed at the frame's time.
  /// Randomness depends only on (seed, frame.index, pixel, stage).
  void apply(Frame& frame, const Caster& caster, std::uint64_t seed) const;

  const NoiseConfig& config() const { return config_; }

 private:
  NoiseConfig config_;
};

}  // namespace kinsim
