#include "render/sensor/noise_config.hpp"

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
  if (name == "kinect-white") {
    // The per-pixel stages with white axial noise and no device distortion: kinsim's Kinect
    // model before the structured-light sensor, kept so earlier data can be made again byte
    // for byte, and as the reference the per-stage validation measures.
    NoiseConfig c;
    c.model = Model::kKinectFast;
    c.distortion.enabled = false;
    c.preset_name = "kinect-white";
    return c;
  }
  if (name == "kinect-fast") {
    NoiseConfig c;
    c.model = Model::kKinectFast;
    // Tuned to the same real-frame statistics as `kinect` (`kinsim validate-real` on PCL's
    // OpenNI grabber frame, docs/noise-model.md): deviates averaged over a 13 px window (the
    // 9 px matching window widened by the IR image's blur); Nguyen's constant term lowered by
    // the share of the variance the device distortion carries and the quadratic one raised to
    // the real frame's growth with depth; less lateral jitter, since a window matcher's error
    // is smooth rather than drawn per pixel.
    c.axial.correlation_px = 13;
    c.axial.base = 0.0008;
    c.axial.quadratic = 0.0026;
    c.lateral.sigma_px = 0.3;
    return c;
  }
  return std::nullopt;
}

std::string NoiseConfig::validate() const {
  std::ostringstream why;
  auto finite = [](double v) { return std::isfinite(v); };
  if (matching_width < 1)
    why << "matching_width must be >= 1, got " << matching_width;
  else if (model == Model::kKinect && matching_width < 2 * matcher.window_px)
    why << "matching_width must be at least twice matcher.window_px (" << matcher.window_px
        << "), got " << matching_width;
  else if (matcher.window_px < 3 || matcher.window_px % 2 == 0 || matcher.window_px > 31)
    why << "matcher.window_px must be odd, 3..31, got " << matcher.window_px;
  else if (!(matcher.reference_depth > 0) || !finite(matcher.reference_depth))
    why << "matcher.reference_depth must be > 0, got " << matcher.reference_depth;
  else if (matcher.search_margin_px < 2 || matcher.search_margin_px > 16)
    why << "matcher.search_margin_px must be in 2..16, got " << matcher.search_margin_px;
  else if (!(pattern.dot_density > 0 && pattern.dot_density <= 1))
    why << "pattern.dot_density must be in (0, 1], got " << pattern.dot_density;
  else if (!(pattern.dot_sigma_px > 0) || !finite(pattern.dot_sigma_px))
    why << "pattern.dot_sigma_px must be > 0, got " << pattern.dot_sigma_px;
  else if (!(ir.ambient >= 0 && ir.speckle_contrast >= 0 && ir.read_noise >= 0 &&
             ir.shot_noise >= 0 && ir.blur_sigma_px >= 0) ||
           !finite(ir.ambient + ir.speckle_contrast + ir.read_noise + ir.shot_noise +
                   ir.blur_sigma_px))
    why << "ir values must be finite and >= 0";
  else if (!(distortion.amplitude_px >= 0) || !finite(distortion.amplitude_px))
    why << "distortion.amplitude_px must be >= 0, got " << distortion.amplitude_px;
  else if (!(distortion.scale_px >= 1) || !finite(distortion.scale_px))
    why << "distortion.scale_px must be >= 1, got " << distortion.scale_px;
  else if (axial.correlation_px < 1 || axial.correlation_px % 2 == 0)
    why << "axial.correlation_px must be odd and >= 1, got " << axial.correlation_px;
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
    case NoiseConfig::Model::kKinectFast:
      return "kinect-fast";
  }
  return "none";
}

std::string noise_name(const NoiseConfig& config) {
  return config.preset_name.empty() ? noise_model_name(config.model) : config.preset_name;
}

const char* lateral_method_name(LateralJitterConfig::Method method) {
  return method == LateralJitterConfig::Method::kRecast ? "recast" : "resample";
}

}  // namespace kinsim
