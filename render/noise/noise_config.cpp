#include "render/noise/noise_config.hpp"

namespace kinsim {

std::optional<NoiseConfig> NoiseConfig::preset(std::string_view name) {
  if (name == "none") return NoiseConfig{};
  return std::nullopt;
}

const char* noise_model_name(NoiseConfig::Model model) {
  switch (model) {
    case NoiseConfig::Model::kNone:
      return "none";
  }
  return "none";
}

}  // namespace kinsim
