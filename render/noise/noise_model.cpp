#include "render/noise/noise_model.hpp"

namespace kinsim {

void NoiseModel::apply(Frame& frame, const Caster& caster, std::uint64_t seed) const {
  (void)frame, (void)caster, (void)seed;  // `none`: the sensor is ideal
}

}  // namespace kinsim
