#pragma once
/// Scene selection and the overrides that render, bench and demo share (the command line binds
/// them in apps/kinsim/cli_options.hpp).

#include <optional>
#include <string>

#include "render/scene/scene_spec.hpp"

namespace kinsim::harness {

struct SceneOverrides {
  std::string scene;  ///< empty: the built-in default scene
  std::string sensor;
  std::optional<int> frames;
  std::optional<long long> seed;
  std::string noise;
  std::string noise_profile;  ///< a profile file, in place of a preset

  /// Loads the scene and applies the overrides; throws SceneError / UsageError.
  SceneSpec load() const;
};

}  // namespace kinsim::harness
