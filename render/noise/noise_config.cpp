#include "render/noise/noise_config.hpp"

namespace kinsim {

const char* noise_model_name(NoiseConfig::Model model) {
  switch (model) {
    case NoiseConfig::Model::kNone:
      return "none";
  }
  return "none";
}

}  // namespace kinsim
