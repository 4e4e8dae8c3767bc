#pragma once
/// Baseline occlusion: a structured-light sensor measures depth only where its projector's
/// pattern lands, so surfaces the projector cannot see return nothing. With the projector
/// `baseline` m along +x of the camera, shadows fall beside the left edges of foreground
/// objects, f * b * (1/z_near - 1/z_far) px wide.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "render/cast/caster.hpp"
#include "render/frame/frame.hpp"
#include "render/sensor/noise_config.hpp"

namespace kinsim {

class ProjectorShadow {
 public:
  explicit ProjectorShadow(ProjectorShadowConfig config) : config_(config) {}

  /// Invalidates depth and points of every pixel whose hit (frame.points, optical frame) the
  /// projector does not see: a surface facing away from it, or anything on the segment from
  /// the hit to the projector (Caster::occluded_towards: one occlusion ray per pixel, in
  /// 16-ray packets over 4x4 tiles). Not thread-safe: keeps a buffer between calls.
  void apply(Frame& frame, const Caster& caster) const;

 private:
  ProjectorShadowConfig config_;
  mutable std::vector<std::uint8_t> lit_;  ///< per pixel: returns depth and faces the projector
};

}  // namespace kinsim
