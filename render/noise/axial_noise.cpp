#include "render/noise/axial_noise.hpp"

namespace kinsim {

double AxialNoise::sigma(double z, double theta) const {
  const double dz = z - config_.z_offset;
  const double t = std::min(theta, M_PI / 2 - double(kMinMargin));
  const double g = t / (M_PI / 2 - t);
  return config_.base + config_.quadratic * dz * dz + config_.angular / std::sqrt(z) * g * g;
}

}  // namespace kinsim
