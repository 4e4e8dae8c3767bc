#pragma once
/// How much a static surface's depth may change between two frames of a Kinect v1 by noise
/// alone: the depth-dependent part of the motion test (Bedkowski §5, KTH §4.1).

#include <cmath>

namespace kinsim::core {

/// t(z) = sigma_factor * sigma_z(z) + step_factor * step(z), in metres, where
/// - sigma_z(z) = base + quadratic * (z - z_offset)^2 is the axial noise of Nguyen, Izadi &
///   Lovell 2012 (3DIMPVT) at normal incidence: 1.9 mm at 1 m, 6.1 mm at 2 m, 14 mm at 3 m;
/// - step(z) = z^2 / (steps_per_px * fb) is the spacing of the disparity levels (Khoshelham &
///   Elberink 2012: 1/8 px disparity steps), since a static surface between two levels can
///   report either one.
/// fb is focal length times baseline at the resolution the sensor matches its pattern on (a
/// Kinect v1 matches at 640 px even for a QVGA stream): 580 px * 0.075 m.
/// With the defaults t is 2.6-3 disparity steps from 1 to 3 m. A static pixel's frame-to-frame
/// difference is a whole number of steps (sigma_z is below one step), 3 steps or more for
/// fewer than 0.1% of the pixels of the default scene (`kinsim validate-motion`); the
/// neighbour and region clean-up remove those isolated pixels.
struct DepthChangeThreshold {
  float base = 0.0012f;       ///< m (Nguyen et al. 2012)
  float quadratic = 0.0019f;  ///< m per m^2
  float z_offset = 0.4f;      ///< m
  float fb = 43.5f;           ///< px m: 580 px * 0.075 m (ROS kinect_calibration, BlenSor)
  float steps_per_px = 8.0f;  ///< 1/8 px disparity refinement
  float sigma_factor = 3.0f;
  float step_factor = 1.0f;

  float sigma_z(float z) const { return base + quadratic * (z - z_offset) * (z - z_offset); }
  float step(float z) const { return z * z / (steps_per_px * fb); }

  /// t(z) expanded to a + b (z - z_offset)^2 + c z^2: what the per-pixel loops evaluate, with
  /// no division.
  struct Polynomial {
    float a = 0, b = 0, c = 0, z_offset = 0;
    float operator()(float z) const {
      const float d = z - z_offset;
      return a + b * (d * d) + c * (z * z);
    }
  };
  Polynomial polynomial() const {
    return {sigma_factor * base, sigma_factor * quadratic, step_factor / (steps_per_px * fb),
            z_offset};
  }
  /// The threshold at depth z (m).
  float operator()(float z) const { return polynomial()(z); }
};

}  // namespace kinsim::core
