#pragma once
/// Geometry every noise stage shares: the resolution the sensor matches its pattern at, and
/// the angle at which a pixel's ray meets its surface.

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "render/sensor/sensor_model.hpp"

namespace kinsim {

/// A Kinect v1 correlates its dot pattern on the 640 px IR image; a narrower depth stream is
/// that result downsampled. Disparity, jitter and window sizes live at the matching resolution.
struct MatchingScale {
  double factor = 1.0;    ///< matching pixels per sensor pixel
  double focal_px = 0.0;  ///< fx at the matching resolution
  double fb = 0.0;        ///< focal_px * baseline: disparity (px) times depth (m)

  static MatchingScale of(const SensorModel& sensor, int matching_width) {
    MatchingScale m;
    m.factor = double(matching_width) / sensor.width;
    m.focal_px = sensor.fx * m.factor;
    m.fb = m.focal_px * sensor.baseline;
    return m;
  }
};

/// cos of the incidence angle between the surface normal `n` (unit) and the ray to `hit`.
inline float cos_incidence(const Eigen::Vector3f& n, const Eigen::Vector3f& hit) {
  const float c = std::abs(n.dot(hit)) / std::sqrt(hit.squaredNorm());
  return std::min(c, 1.0f);
}

/// Per-pixel optical rays (x[u], y[v], 1) of a sensor, as tables: no division in pixel loops.
struct RayTable {
  std::vector<float> x, y;
  void build(const SensorModel& s) {
    x.resize(std::size_t(s.width));
    y.resize(std::size_t(s.height));
    for (int u = 0; u < s.width; ++u) x[std::size_t(u)] = s.ray(float(u), 0.f).x();
    for (int v = 0; v < s.height; ++v) y[std::size_t(v)] = s.ray(0.f, float(v)).y();
  }
};

}  // namespace kinsim
