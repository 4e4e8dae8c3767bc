#pragma once
/// How far static surfaces' normals turn between two frames by noise alone, measured on the
/// pair itself, depth band by depth band: the normal-turn part of the motion test.
///
/// A Kinect's depth error is correlated over its 9x9 matching window, and a static pixel flips
/// between neighbouring disparity levels from frame to frame (more often the farther it is), so
/// windowed normals of a static wall turn by a few degrees in blobs, and more with distance. A
/// fixed angle is either too small far away or too large near by; the turn a static surface
/// shows at that depth, in this very pair, is the yardstick that fits every noise model.

#include <array>

#include <Eigen/Core>

#include "core/motion/depth_change_threshold.hpp"

namespace kinsim::core {

struct TurnNoise {
  static constexpr float kBandMetres = 0.25f;
  static constexpr int kBands = 40;  ///< 0-10 m
  /// A pixel's normals turned when their dot product is below its depth band's limit.
  std::array<float, kBands> cos_limit{};

  static float band_of(float z) {  // NaN and negative depths: band 0, without UB
    const float q = z * (1.0f / kBandMetres);
    const float lo = q > 0.0f ? q : 0.0f;
    return lo < float(kBands - 1) ? lo : float(kBands - 1);
  }
  float limit_at(float z) const { return cos_limit[std::size_t(int(band_of(z)))]; }
};

struct TurnNoiseOptions {
  float min_angle_deg = 8.0f;  ///< never below this
  /// A turn counts when it exceeds this many times the band's median static turn. 0: the
  /// fixed angle alone.
  float median_factor = 3.0f;
  /// Bands with fewer sampled static pixels take the fixed angle.
  int min_samples = 200;
};

/// Samples about 20000 pixels (every k-th of every k-th row) whose depth stayed (within `limit`)
/// and whose normals are both trusted (curvature <= max_curvature); per band (with at least
/// min_samples), the median turn. Noise does not fall with depth, so each band's yardstick is
/// the smallest median at its depth or beyond: a band that a moving object fills takes the
/// figure of the farther, static ones. The limit is the yardstick times the factor, at least
/// the fixed angle. Deterministic: integer histograms, one thread.
TurnNoise measure_turn_noise(const Eigen::Vector3f* prev, const Eigen::Vector3f* cur,
                             const Eigen::Vector3f* prev_n, const Eigen::Vector3f* cur_n,
                             const float* prev_c, const float* cur_c, int width, int height,
                             const DepthChangeThreshold::Polynomial& limit, float max_curvature,
                             const TurnNoiseOptions& options);

}  // namespace kinsim::core
