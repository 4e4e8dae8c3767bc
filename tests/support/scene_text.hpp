#pragma once
/// Scenes parsed from YAML text in a test, and the one-line error a bad one gives.

#include <string>

#include "render/scene/scene_spec.hpp"

namespace kinsim::testing {

inline SceneSpec parse_scene_text(const std::string& yaml, const std::string& base_dir = ".") {
  return parse_scene(yaml, "test.yaml", base_dir);
}

/// The message of the SceneError that parsing `yaml` throws ("" if none).
inline std::string scene_error_of(const std::string& yaml, const std::string& base_dir = ".") {
  try {
    parse_scene_text(yaml, base_dir);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace kinsim::testing
