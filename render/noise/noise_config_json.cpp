#include "render/noise/noise_config_json.hpp"

#include <nlohmann/json.hpp>

namespace kinsim {

nlohmann::json noise_config_json(const NoiseConfig& c) {
  nlohmann::json j;
  j["model"] = noise_model_name(c.model);
  if (!c.enabled()) return j;
  if (!c.profile.empty()) j["profile"] = c.profile;
  if (!c.preset_name.empty()) j["preset"] = c.preset_name;
  j["matching_width"] = c.matching_width;
  j["distortion"] = {{"enabled", c.distortion.enabled},
                     {"amplitude_px", c.distortion.amplitude_px},
                     {"scale_px", c.distortion.scale_px}};
  j["shadow"] = {{"enabled", c.shadow.enabled}};
  j["quantization"] = {{"enabled", c.quantization.enabled},
                       {"steps_per_px", c.quantization.steps_per_px},
                       {"depth_unit", c.quantization.depth_unit}};
  if (c.model == NoiseConfig::Model::kKinect) {
    j["pattern"] = {{"device_seed", c.pattern.device_seed},
                    {"dot_density", c.pattern.dot_density},
                    {"dot_sigma_px", c.pattern.dot_sigma_px},
                    {"registration_gain", c.pattern.registration_gain}};
    j["ir"] = {{"ambient", c.ir.ambient},
               {"speckle_contrast", c.ir.speckle_contrast},
               {"read_noise", c.ir.read_noise},
               {"shot_noise", c.ir.shot_noise},
               {"blur_sigma_px", c.ir.blur_sigma_px}};
    j["matcher"] = {{"window_px", c.matcher.window_px},
                    {"reference_depth", c.matcher.reference_depth},
                    {"search_margin_px", c.matcher.search_margin_px},
                    {"min_score", c.matcher.min_score},
                    {"uniqueness", c.matcher.uniqueness},
                    {"min_contrast", c.matcher.min_contrast}};
    j["dropout"] = {{"range", c.dropout.range}};
    return j;
  }
  j["lateral"] = {{"enabled", c.lateral.enabled},
                  {"sigma_px", c.lateral.sigma_px},
                  {"method", lateral_method_name(c.lateral.method)}};
  j["axial"] = {{"enabled", c.axial.enabled},     {"base", c.axial.base},
                {"quadratic", c.axial.quadratic}, {"z_offset", c.axial.z_offset},
                {"angular", c.axial.angular},     {"correlation_px", c.axial.correlation_px}};
  j["dropout"] = {
      {"enabled", c.dropout.enabled},         {"range", c.dropout.range},
      {"grazing_deg", c.dropout.grazing_deg}, {"grazing_ramp_deg", c.dropout.grazing_ramp_deg},
      {"window_px", c.dropout.window_px},     {"min_consistent", c.dropout.min_consistent},
      {"jump_px", c.dropout.jump_px}};
  return j;
}

}  // namespace kinsim
