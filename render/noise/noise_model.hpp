#pragma once
/// The sensor noise model applied to a clean ray-cast frame. `kinect` runs the structured-light
/// sensor (structured_light.hpp); `kinect-fast` runs per-pixel stages in order:
///   0. DisparityDistortion the device's smooth disparity error field
///   1. LateralJitter      where each pixel samples the scene (sub-pixel Gaussian)
///   2. ProjectorShadow    only what the projector also sees returns depth
///   3. AxialNoise         Gaussian along the ray, sigma(z, theta), its deviates averaged
///                         over the matcher's window (axial.correlation_px)
///   4. DisparityQuantizer 1/8 px disparity levels, whole millimetres
///   5. Dropouts           range, grazing incidence, correlation window across jumps
/// then points are recomputed from the final depth on each pixel's own ray.

#include <cstdint>
#include <memory>
#include <vector>

#include "render/cast/caster.hpp"
#include "render/frame/frame.hpp"
#include "render/noise/axial_noise.hpp"
#include "render/noise/disparity_quantizer.hpp"
#include "render/noise/dropouts.hpp"
#include "render/noise/lateral_jitter.hpp"
#include "render/noise/noise_geometry.hpp"
#include "render/noise/projector_shadow.hpp"
#include "render/noise/structured_light/structured_light.hpp"
#include "render/sensor/noise_config.hpp"

namespace kinsim {

/// Wall time in ms of each part of one NoiseModel::apply, for `kinsim bench render`. The
/// structured-light sensor (`kinect`) fills them with its own stages, as noted.
struct NoiseStageTimes {
  double lateral = 0;    ///< lateral jitter (kinect: casting the matching-resolution image)
  double shadow = 0;     ///< projector shadow: facing test and occlusion rays
  double window = 0;     ///< preparing the correlation window test (kinect: the IR image)
  double per_pixel = 0;  ///< window test, axial noise, quantization, dropouts, points
                         ///< (kinect: window matching and depth)
};

class NoiseModel {
 public:
  explicit NoiseModel(NoiseConfig config);

  /// Turns the clean frame (depth == gt_depth) into what the sensor reports: depth, points and
  /// normals change, gt_depth and the labels stay. `caster` is committed at the frame's time.
  /// Randomness depends only on (seed, frame.index, pixel, stage), so the output is the same
  /// for any thread count. Keeps scratch buffers between calls: call from one thread.
  void apply(Frame& frame, const Caster& caster, std::uint64_t seed) const;

  const NoiseConfig& config() const { return config_; }
  /// Where the last apply() spent its time.
  const NoiseStageTimes& last_stage_times() const { return times_; }

 private:
  void per_pixel_stages(Frame& frame, const MatchingScale& matching, const CounterRng& rng,
                        int threads) const;
  void distort(Frame& frame, const MatchingScale& matching) const;
  void correlate_axial_deviates(const Frame& frame, const MatchingScale& matching,
                                const CounterRng& rng, int threads) const;

  NoiseConfig config_;
  LateralJitter lateral_;
  ProjectorShadow shadow_;
  AxialNoise axial_;
  DisparityQuantizer quantizer_;
  Dropouts dropouts_;
  mutable RayTable rays_;
  mutable DisparityQuantizer::Levels levels_;
  std::unique_ptr<StructuredLight> structured_;
  mutable std::unique_ptr<DisparityDistortion> distortion_;  ///< kinect-fast, per geometry
  mutable std::vector<float> correlated_;                    ///< averaged axial deviates
  mutable std::vector<float> white_, box_rows_;  ///< their white draws, and the row sums
  mutable NoiseStageTimes times_;
};

}  // namespace kinsim
