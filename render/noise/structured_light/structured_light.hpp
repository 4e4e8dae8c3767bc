#pragma once
/// The `kinect` noise model: the Kinect v1's depth made the way the sensor makes it.
///   1. ProjectorShadow  what the projector lights (occlusion rays towards it)
///   2. IrImage          the dot pattern on the lit surfaces as the IR camera sees it
///   3. BlockMatcher     window correlation against the reference pattern, 1/8 px disparity
///   4. depth            z = f b / (f b / z_ref - d), whole millimetres, the range limits
/// on the 640 px IR image; narrower streams take every k-th pixel of its depth. The pattern
/// and the device's disparity distortion belong to the device (pattern.device_seed), the laser
/// speckle to the surfaces where they are, the IR camera's noise to the frame.

#include <cstdint>
#include <memory>
#include <vector>

#include "render/cast/caster.hpp"
#include "render/frame/frame.hpp"
#include "render/noise/projector_shadow.hpp"
#include "render/noise/structured_light/block_matcher.hpp"
#include "render/noise/structured_light/disparity_distortion.hpp"
#include "render/noise/structured_light/ir_image.hpp"
#include "render/noise/structured_light/speckle_pattern.hpp"
#include "render/sensor/noise_config.hpp"

namespace kinsim {

class StructuredLight {
 public:
  explicit StructuredLight(const NoiseConfig& config);

  /// Replaces depth, points and normals of the clean frame (depth == gt_depth) with what the
  /// sensor reports; ground truth stays. `caster` is committed at the frame's time. Not
  /// thread-safe: keeps the device's pattern and scratch images between calls.
  void apply(Frame& frame, const Caster& caster, std::uint64_t seed) const;

  /// Wall time (ms) of each stage of the last apply().
  struct Times {
    double cast = 0, shadow = 0, ir = 0, match = 0;
  };
  const Times& last_times() const { return times_; }

 private:
  Frame& matching_frame(Frame& frame, const Caster& caster) const;
  void prepare_device(const SensorModel& matching, int threads) const;
  void report_depth(const Frame& matching, Frame& frame, int threads) const;

  NoiseConfig config_;
  ProjectorShadow shadow_;
  IrImage ir_image_;
  BlockMatcher matcher_;
  mutable std::unique_ptr<SpecklePattern> pattern_;
  mutable ReferencePattern reference_;
  mutable Frame matching_;
  mutable std::vector<float> reflectance_, by_instance_, ir_, true_disparity_, disparity_;
  mutable std::vector<std::uint64_t> speckle_keys_;
  mutable Times times_;
};

/// The sensor at the resolution it matches on: `width` px wide, same field of view, its pixel
/// (k u, k v) on the ray of the stream's pixel (u, v) for k = width / sensor.width.
SensorModel matching_sensor(const SensorModel& sensor, int width);

}  // namespace kinsim
