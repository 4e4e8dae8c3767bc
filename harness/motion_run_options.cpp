#include "harness/motion_run_options.hpp"

#include <cstdio>
#include <cstdlib>

#include "harness/usage.hpp"

namespace kinsim::harness {

void MotionRunOptions::validate() const {
  const core::MotionOptions& m = motion;
  if (!(m.depth.sigma_factor >= 0) || !(m.depth.step_factor >= 0))
    throw UsageError("--sigma-factor and --step-factor must be >= 0");
  if (!(m.depth.fb > 0)) throw UsageError("--fb must be > 0");
  if (!(m.normal_angle_deg > 0 && m.normal_angle_deg <= 180))
    throw UsageError("--angle must be in (0, 180] degrees");
  if (!(m.max_curvature >= 0)) throw UsageError("--max-curvature must be >= 0");
  if (!(m.baseline >= 0)) throw UsageError("--baseline must be >= 0 (metres)");
  if (m.shadow_margin_px < 0) throw UsageError("--shadow-margin must be >= 0");
  if (m.search_px < 0 || m.search_px > 5) throw UsageError("--search must be in 0..5 pixels");
  if (m.min_neighbours < 0 || m.min_neighbours > 8)
    throw UsageError("--min-neighbours must be in 0..8");
  if (m.min_region_pixels < 1) throw UsageError("--min-region must be >= 1");
  if (normal_method != "fast" && normal_method != "exact")
    throw UsageError("--normals must be fast or exact, not '" + normal_method + "'");
  if (!(normal_radius > 0)) throw UsageError("--normal-radius must be > 0 (metres)");
  if (!(normal_window_px >= 1)) throw UsageError("--normal-window must be >= 1 (pixels)");
}

core::NormalOptions MotionRunOptions::normal_options(int threads) const {
  core::NormalOptions n;
  n.method = normal_method == "exact" ? core::NormalMethod::kExact : core::NormalMethod::kFast;
  n.radius = normal_radius;
  n.normal_smoothing_size = normal_window_px;
  n.threads = threads;
  return n;
}

namespace {

/// A float parameter as the decimal it was written as (0.0012, not 0.0012000000569969416).
double decimal(float f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", double(f));
  return std::strtod(buf, nullptr);
}

}  // namespace

nlohmann::json MotionRunOptions::json() const {
  const core::MotionOptions& m = motion;
  const core::DepthChangeThreshold& d = m.depth;
  nlohmann::json normals = {{"method", normal_method}};
  if (normal_method == "exact")
    normals["radius_m"] = decimal(normal_radius);
  else
    normals["window_px"] = decimal(normal_window_px);
  return {{"depth_threshold",
           {{"formula", "sigma_factor * sigma_z(z) + step_factor * z^2 / (steps_per_px * fb)"},
            {"sigma_z", "base + quadratic * (z - z_offset)^2"},
            {"base_m", decimal(d.base)},
            {"quadratic_m_per_m2", decimal(d.quadratic)},
            {"z_offset_m", decimal(d.z_offset)},
            {"sigma_factor", decimal(d.sigma_factor)},
            {"fb_px_m", decimal(d.fb)},
            {"steps_per_px", decimal(d.steps_per_px)},
            {"step_factor", decimal(d.step_factor)}}},
          {"normal_angle_deg", decimal(m.normal_angle_deg)},
          {"turn_median_factor", decimal(m.turn_median_factor)},
          {"max_curvature", decimal(m.max_curvature)},
          {"shadow", {{"baseline_m", decimal(m.baseline)}, {"margin_px", m.shadow_margin_px}}},
          {"appear_vanish", m.appear_vanish},
          {"search_px", m.search_px},
          {"min_neighbours", m.min_neighbours},
          {"min_region_pixels", m.min_region_pixels},
          {"min_depth_share", decimal(m.min_depth_share)},
          {"restore_rim", m.restore_rim},
          {"normals", normals}};
}

}  // namespace kinsim::harness
