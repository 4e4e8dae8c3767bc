#pragma once
/// scenes/default.yaml, compiled in so `kinsim render` works with no scene file.

#include <string>

namespace kinsim {

/// The text of scenes/default.yaml as it was when kinsim was built.
const std::string& default_scene_yaml();
/// The name messages use for it.
inline const char* default_scene_name() {
  return "scenes/default.yaml (built in)";
}

}  // namespace kinsim
