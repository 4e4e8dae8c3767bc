#pragma once
/// Depth as the 16-bit integers depth images carry, shared by every layout that writes them.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace kinsim {

/// Depth in whole units of 1/per_metre m (1000: millimetres, as OpenNI and the Kinect SDK give
/// it; 5000: TUM RGB-D), 0 = no return.
inline std::vector<std::uint16_t> depth_units(const std::vector<float>& depth, double per_metre) {
  std::vector<std::uint16_t> out(depth.size(), 0);
  for (std::size_t i = 0; i < depth.size(); ++i) {
    const float z = depth[i];
    if (!std::isfinite(z)) continue;
    const double v = std::round(z * per_metre);
    out[i] = static_cast<std::uint16_t>(std::clamp(v, 0.0, 65535.0));
  }
  return out;
}

}  // namespace kinsim
