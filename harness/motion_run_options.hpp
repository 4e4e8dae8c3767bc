#pragma once
/// The motion detector's parameters for a run and its report, shared by
/// `kinsim motion` and `kinsim validate-motion` (the command line binds them in
/// apps/kinsim/cli_options.hpp).

#include <string>

#include <nlohmann/json.hpp>

#include "core/motion/motion_detection.hpp"
#include "core/normals/normal_estimation.hpp"

namespace kinsim::harness {

struct MotionRunOptions {
  core::MotionOptions motion;
  /// Normals for the turn test when the input has none: method and radius. Exact normals over
  /// 5 cm: on the structured-light noise (`kinect`) 20-pixel fast normals lose the rolling
  /// ball's turn in the correlated error (recall 0.69 against 0.91, validate-motion), and 3 cm
  /// neighbourhoods are too small for it (0.57).
  std::string normal_method = "exact";
  float normal_radius = 0.05f;
  /// Fast method's window. 20 rather than IntegralImageNormalEstimation's 10: at 1.5-3.5 m the
  /// Kinect's disparity steps tilt 10-pixel windows by 4-18 deg (median) from frame to frame,
  /// 30-pixel windows by 0.9-1.5 deg; 20 gave the best precision and recall (validate-motion).
  float normal_window_px = 20.0f;

  /// Throws UsageError for values out of range.
  void validate() const;
  core::NormalOptions normal_options(int threads) const;
  nlohmann::json json() const;
};

}  // namespace kinsim::harness
