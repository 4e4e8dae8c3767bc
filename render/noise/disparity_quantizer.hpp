#pragma once
/// Disparity quantization: the Kinect refines its matches to 1/8 px, so depth z = f * b / d
/// takes discrete levels spaced z^2 / (8 * f * b) apart (Khoshelham & Elberink 2012: 2.85e-3 *
/// z^2 m), and reports them in whole millimetres (OpenNI, Kinect SDK).

#include "render/frame/frame.hpp"
#include "render/noise/noise_config.hpp"

namespace kinsim {

class DisparityQuantizer {
 public:
  explicit DisparityQuantizer(DisparityQuantizationConfig config) : config_(config) {}

  /// Depth z (m) snapped to the nearest disparity level for focal * baseline `fb` (px * m),
  /// then to depth_unit. NaN where the disparity rounds to 0 (infinitely far).
  float quantize(float z, double fb) const;

  /// Spacing of adjacent disparity levels at depth z (m), to first order: z^2 / (steps * fb).
  double step_at(double z, double fb) const { return z * z / (config_.steps_per_px * fb); }

  /// Quantizes every valid depth with the disparity of the matching resolution (`fb` from
  /// MatchingScale), whatever the stream's own resolution.
  void apply(Frame& frame, double fb, int threads) const;

 private:
  DisparityQuantizationConfig config_;
};

}  // namespace kinsim
