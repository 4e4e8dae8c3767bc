#pragma once
/// The `noise:` entry of a scene, and noise profiles (`kinsim noise fit` writes them): a model
/// name, or a mapping with the model (or a `profile` file) and per-stage overrides. Every key is
/// checked; errors name the file and line.

#include <filesystem>
#include <string>

#include <yaml-cpp/yaml.h>

#include "render/sensor/noise_config.hpp"
#include "render/scene/yaml_reader.hpp"

namespace kinsim {

/// `node` as read by `in`; a `profile:` path is resolved against `base_dir`.
NoiseConfig parse_noise(const YAML::Node& node, const YamlReader& in,
                        const std::filesystem::path& base_dir);

/// A noise profile file: its root is a noise mapping (as a scene's `noise:` entry).
NoiseConfig load_noise_profile(const std::filesystem::path& file);

/// The profile as YAML text that load_noise_profile reads back to the same config; `comment`
/// lines (without '#') open the file.
std::string noise_profile_yaml(const NoiseConfig& config, const std::string& comment);

}  // namespace kinsim
