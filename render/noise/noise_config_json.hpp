#pragma once
/// NoiseConfig as JSON, for manifests and reports: the adaptor at the I/O edge, so the noise
/// headers themselves stay free of JSON types.

#include <nlohmann/json_fwd.hpp>

#include "render/sensor/noise_config.hpp"

namespace kinsim {

/// {"model": "kinect", "matching_width": 640, "lateral": {...}, ...}; {"model": "none"} alone
/// for the ideal sensor. Keys are the scene file's.
nlohmann::json noise_config_json(const NoiseConfig& config);

}  // namespace kinsim
