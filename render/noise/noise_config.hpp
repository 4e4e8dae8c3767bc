#pragma once
/// Which sensor noise model a scene asks for. `none` gives the ideal ray-cast sensor.

#include <string>

namespace kinsim {

struct NoiseConfig {
  enum class Model { kNone };
  Model model = Model::kNone;
};

const char* noise_model_name(NoiseConfig::Model model);

}  // namespace kinsim
