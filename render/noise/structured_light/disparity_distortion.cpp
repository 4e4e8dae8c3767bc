#include "render/noise/structured_light/disparity_distortion.hpp"

#include <algorithm>
#include <cmath>

#include "render/noise/counter_rng.hpp"

namespace kinsim {

namespace {

/// A standard normal from two hashes (Box-Muller).
double gaussian(std::uint64_t key) {
  const double u1 = (double(splitmix64(key) >> 11) + 1.0) * 0x1p-53;
  const double u2 = double(splitmix64(key ^ 0xabcdefull) >> 11) * 0x1p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

double smoothstep(double t) {
  return t * t * (3 - 2 * t);
}

}  // namespace

DisparityDistortion::DisparityDistortion(const DisparityDistortionConfig& config,
                                         std::uint64_t device_seed, int width, int height)
    : width_(width), height_(height), field_(std::size_t(width) * std::size_t(height), 0.f) {
  if (!config.enabled || !(config.amplitude_px > 0)) return;
  const double step = std::max(1.0, config.scale_px);
  const int gw = int(std::ceil(width / step)) + 2, gh = int(std::ceil(height / step)) + 2;
  std::vector<double> grid(std::size_t(gw) * std::size_t(gh));
  const std::uint64_t device = splitmix64(device_seed ^ 0xd157d157d157d157ull);
  for (std::size_t k = 0; k < grid.size(); ++k) grid[k] = gaussian(device + k * 0x9E37ull);
  double sum2 = 0;
  for (int v = 0; v < height; ++v) {
    const double gy = v / step;
    const int y0 = int(gy);
    const double ty = smoothstep(gy - y0);
    for (int u = 0; u < width; ++u) {
      const double gx = u / step;
      const int x0 = int(gx);
      const double tx = smoothstep(gx - x0);
      auto g = [&](int x, int y) {
        return grid[std::size_t(y) * std::size_t(gw) + std::size_t(x)];
      };
      const double top = g(x0, y0) + tx * (g(x0 + 1, y0) - g(x0, y0));
      const double bottom = g(x0, y0 + 1) + tx * (g(x0 + 1, y0 + 1) - g(x0, y0 + 1));
      const double value = top + ty * (bottom - top);
      field_[std::size_t(v) * std::size_t(width) + std::size_t(u)] = float(value);
      sum2 += value * value;
    }
  }
  // Interpolation lowers the variance of the grid's values; scale back to the RMS asked for.
  const double scale = config.amplitude_px / std::sqrt(sum2 / double(field_.size()));
  for (float& f : field_) f = float(f * scale);
}

float DisparityDistortion::at(int u, int v) const {
  u = std::clamp(u, 0, width_ - 1);
  v = std::clamp(v, 0, height_ - 1);
  return field_[std::size_t(v) * std::size_t(width_) + std::size_t(u)];
}

}  // namespace kinsim
