#include "render/noise/axial_noise.hpp"

#include <algorithm>
#include <cmath>

#include "common/parallel.hpp"
#include "render/noise/noise_geometry.hpp"

namespace kinsim {

namespace {
constexpr double kHalfPi = M_PI / 2;
constexpr double kMinGrazingMargin = M_PI / 180;  // 1 deg
}  // namespace

double AxialNoise::sigma(double z, double theta) const {
  const double dz = z - config_.z_offset;
  const double t = std::min(theta, kHalfPi - kMinGrazingMargin);
  const double g = t / (kHalfPi - t);
  return config_.base + config_.quadratic * dz * dz + config_.angular / std::sqrt(z) * g * g;
}

void AxialNoise::apply(Frame& frame, const CounterRng& rng, int threads) const {
  if (!config_.enabled) return;
  const float base = float(config_.base), quadratic = float(config_.quadratic);
  const float z0 = float(config_.z_offset), angular = float(config_.angular);
  const float max_theta = float(kHalfPi - kMinGrazingMargin);
  const std::size_t W = std::size_t(frame.width());
  parallel_for(std::size_t(frame.height()), threads, [&](std::size_t v) {
    for (std::size_t i = v * W; i < (v + 1) * W; ++i) {
      const float z = frame.depth[i];
      if (!std::isfinite(z)) continue;
      const float theta =
          std::min(std::acos(cos_incidence(frame.normals[i], frame.points[i])), max_theta);
      const float g = theta / (float(kHalfPi) - theta);
      const float sigma = base + quadratic * (z - z0) * (z - z0) + angular / std::sqrt(z) * g * g;
      frame.depth[i] = z + sigma * rng.gaussian(i, NoiseStream::kAxial);
    }
  });
}

}  // namespace kinsim
