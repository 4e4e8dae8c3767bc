#include "render/noise/axial_noise.hpp"
#include "common/numbers.hpp"

namespace kinsim {

double AxialNoise::sigma(double z, double theta) const {
  const double dz = z - config_.z_offset;
  const double t = std::min(theta, kPi / 2 - double(kMinMargin));
  const double g = t / (kPi / 2 - t);
  return config_.base + config_.quadratic * dz * dz + config_.angular / std::sqrt(z) * g * g;
}

}  // namespace kinsim
