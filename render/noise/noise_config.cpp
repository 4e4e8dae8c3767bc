#include "render/noise/noise_config.hpp"

#include <cmath>
#include <sstream>

namespace kinsim {

std::optional<NoiseConfig> NoiseConfig::preset(std::string_view name) {
  if (name == "none") return NoiseConfig{};
  if (name == "kinect") {
    NoiseConfig c;
    c.model = Model::kKinect;
    return c;
  }
  return std::nullopt;
}

std::string NoiseConfig::validate() const {
  std::ostringstream why;
  auto finite = [](double v) { return std::isfinite(v); };
  if (matching_width < 1)
    why << "matching_width must be >= 1, got " << matching_width;
  else if (!(lateral.sigma_px >= 0) || !finite(lateral.sigma_px))
    why << "lateral.sigma_px must be >= 0, got " << lateral.sigma_px;
  else if (!(axial.base >= 0) || !(axial.quadratic >= 0) || !(axial.angular >= 0) ||
           !finite(axial.base + axial.quadratic + axial.angular + axial.z_offset))
    why << "axial coefficients must be >= 0";
  else if (!(quantization.steps_per_px > 0) || !finite(quantization.steps_per_px))
    why << "quantization.steps_per_px must be > 0, got " << quantization.steps_per_px;
  else if (!(quantization.depth_unit >= 0) || !finite(quantization.depth_unit))
    why << "quantization.depth_unit must be >= 0, got " << quantization.depth_unit;
  else if (!(dropout.grazing_deg > 0 && dropout.grazing_deg <= 90))
    why << "dropout.grazing_deg must be in (0, 90], got " << dropout.grazing_deg;
  else if (!(dropout.grazing_ramp_deg >= 0 && dropout.grazing_ramp_deg < 90))
    why << "dropout.grazing_ramp_deg must be in [0, 90), got " << dropout.grazing_ramp_deg;
  else if (dropout.window_px < 1 || dropout.window_px % 2 == 0 || dropout.window_px > 63)
    why << "dropout.window_px must be odd, 1..63, got " << dropout.window_px;
  else if (!(dropout.min_consistent >= 0 && dropout.min_consistent <= 1))
    why << "dropout.min_consistent must be in [0, 1], got " << dropout.min_consistent;
  else if (!(dropout.jump_px > 0) || !finite(dropout.jump_px))
    why << "dropout.jump_px must be > 0, got " << dropout.jump_px;
  return why.str();
}

const char* noise_model_name(NoiseConfig::Model model) {
  switch (model) {
    case NoiseConfig::Model::kNone:
      return "none";
    case NoiseConfig::Model::kKinect:
      return "kinect";
  }
  return "none";
}

const char* lateral_method_name(LateralJitterConfig::Method method) {
  return method == LateralJitterConfig::Method::kRecast ? "recast" : "resample";
}

}  // namespace kinsim
