#pragma once
/// Axial noise: Gaussian error along the ray, growing with depth and towards grazing incidence
/// (Nguyen, Izadi & Lovell 2012, "Modeling Kinect sensor noise for improved 3D reconstruction
/// and tracking", 3DIMPVT).

#include <algorithm>
#include <cmath>

#include "render/sensor/noise_config.hpp"
#include "render/noise/noise_math.hpp"

namespace kinsim {

class AxialNoise {
 public:
  explicit AxialNoise(AxialNoiseConfig config)
      : config_(config),
        base_(float(config.base)),
        quadratic_(float(config.quadratic)),
        z_offset_(float(config.z_offset)),
        angular_(float(config.angular)) {}

  bool enabled() const { return config_.enabled; }

  /// sigma_z in m at depth z (m) and incidence theta (rad). theta is held 1 deg short of 90 so
  /// that sigma stays finite on edge-on surfaces (which the grazing dropout removes anyway).
  double sigma(double z, double theta) const;

  /// The same from cos(theta), as the pixel loop has it: pi/2 - theta = asin(cos theta) needs
  /// no acos and stays exact towards 90 deg.
  float sigma_at(float z, float cos_theta) const {
    const float margin = std::max(noise_math::asin(cos_theta), kMinMargin);
    const float theta = kHalfPi - margin, dz = z - z_offset_;
    return base_ + quadratic_ * dz * dz +
           angular_ * theta * theta / (margin * margin * std::sqrt(z));
  }

  /// Depth z perturbed by the standard normal deviate `normal`.
  float perturb(float z, float cos_theta, float normal) const {
    return z + sigma_at(z, cos_theta) * normal;
  }

 private:
  static constexpr float kHalfPi = 1.57079633f;
  static constexpr float kMinMargin = 0.0174532925f;  ///< 1 deg

  AxialNoiseConfig config_;
  float base_, quadratic_, z_offset_, angular_;
};

}  // namespace kinsim
