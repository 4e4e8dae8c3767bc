#include "render/noise/noise_config_json.hpp"

#include <nlohmann/json.hpp>

namespace kinsim {

nlohmann::json noise_config_json(const NoiseConfig& c) {
  nlohmann::json j;
  j["model"] = noise_model_name(c.model);
  if (!c.enabled()) return j;
  j["matching_width"] = c.matching_width;
  j["lateral"] = {{"enabled", c.lateral.enabled},
                  {"sigma_px", c.lateral.sigma_px},
                  {"method", lateral_method_name(c.lateral.method)}};
  j["shadow"] = {{"enabled", c.shadow.enabled}};
  j["axial"] = {{"enabled", c.axial.enabled},
                {"base", c.axial.base},
                {"quadratic", c.axial.quadratic},
                {"z_offset", c.axial.z_offset},
                {"angular", c.axial.angular}};
  j["quantization"] = {{"enabled", c.quantization.enabled},
                       {"steps_per_px", c.quantization.steps_per_px},
                       {"depth_unit", c.quantization.depth_unit}};
  j["dropout"] = {
      {"enabled", c.dropout.enabled},         {"range", c.dropout.range},
      {"grazing_deg", c.dropout.grazing_deg}, {"grazing_ramp_deg", c.dropout.grazing_ramp_deg},
      {"window_px", c.dropout.window_px},     {"min_consistent", c.dropout.min_consistent},
      {"jump_px", c.dropout.jump_px}};
  return j;
}

}  // namespace kinsim
