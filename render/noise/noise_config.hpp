#pragma once
/// Which sensor noise model a scene asks for, and each stage's parameters. `none` gives the
/// ideal ray-cast sensor.

#include <optional>
#include <string>
#include <string_view>

namespace kinsim {

struct NoiseConfig {
  enum class Model { kNone };
  Model model = Model::kNone;

  /// "none" (and, once available, other named models); nullopt for an unknown name.
  static std::optional<NoiseConfig> preset(std::string_view name);
  bool enabled() const { return model != Model::kNone; }
};

const char* noise_model_name(NoiseConfig::Model model);

}  // namespace kinsim
