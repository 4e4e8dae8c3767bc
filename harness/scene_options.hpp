#pragma once
/// Scene selection and the overrides that render, bench and demo share.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "render/scene/scene_spec.hpp"

namespace kinsim::cli {

struct SceneOptions {
  std::string scene;  ///< empty: the built-in default scene
  std::string sensor;
  std::optional<int> frames;
  std::optional<long long> seed;
  std::string noise;
  std::string noise_profile;

  /// Adds --sensor, --frames, --seed, --noise, --noise-profile to `cmd` (the positional SCENE
  /// separately).
  void add_overrides(CLI::App* cmd);
  /// Loads the scene and applies the overrides; throws SceneError / UsageError.
  SceneSpec load() const;
};

}  // namespace kinsim::cli
