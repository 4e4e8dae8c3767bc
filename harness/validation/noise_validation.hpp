#pragma once
/// kinsim validate-noise: renders targets with known geometry through the Kinect noise model
/// and measures what the literature predicts — axial sigma against Nguyen et al. 2012, depth
/// level spacing against Khoshelham & Elberink 2012 and a real Kinect frame, dropouts against
/// incidence, the projector shadow against the baseline geometry.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/sensor/noise_config.hpp"
#include "render/sensor/sensor_model.hpp"

namespace kinsim::harness {

/// One pass/fail check: |measured - expected| <= tolerance (times |expected| when relative).
struct NoiseCriterion {
  std::string group, name, unit;
  double measured = 0, expected = 0, tolerance = 0;
  bool relative = true;
  bool passed = false;
};

/// A plane facing the sensor at depth z.
struct PlaneMeasurement {
  std::string sensor;
  double z = 0;
  int pixels = 0;                   ///< pixels on the plane
  double sigma_axial = 0;           ///< m, axial stage alone
  double sigma_nguyen = 0;          ///< m, Nguyen et al. at normal incidence
  double sigma_total = 0;           ///< m, every stage
  double sigma_total_expected = 0;  ///< sqrt(sigma_z^2 + step^2/12 + unit^2/12)
  double valid_fraction = 0;        ///< every stage
  int levels = 0;                   ///< distinct disparity levels (exact lattice)
  double spacing_lattice = 0;       ///< m, median spacing of the levels, no millimetre rounding
  double spacing_reported = 0;      ///< m, the same on the millimetre depths the sensor reports
  double step_formula = 0;          ///< m, z^2 / (8 f b)
  double step_khoshelham = 0;       ///< m, 2.85e-3 z^2
};

/// A plane through (0, 0, 1.5 m) turned about the vertical by `angle_deg`, measured on a
/// central crop.
struct TiltMeasurement {
  double angle_deg = 0;
  int pixels = 0;                   ///< crop pixels on the plane within 10% of 1.5 m
  int valid = 0;                    ///< of those, with a return (every stage)
  double sigma_axial = 0;           ///< m, axial stage alone
  double sigma_expected = 0;        ///< m, Nguyen et al. at each pixel's own depth and angle
  double sigma_nominal = 0;         ///< m, Nguyen et al. at 1.5 m and angle_deg
  double sigma_total = 0;           ///< m, every stage, surviving pixels
  double sigma_total_expected = 0;  ///< adds lateral jitter along the slope and quantization
  double dropout_fraction = 0;      ///< every stage
};

/// Shadow band widths beside a box face at 1.0 m in front of a wall at 1.5 m.
struct ShadowMeasurement {
  std::string sensor;
  double expected_px = 0;                      ///< f b (1/z_near - 1/z_far)
  double left_px = 0, right_px = 0;            ///< shadow stage alone (median over rows)
  double left_full_px = 0, right_full_px = 0;  ///< every stage: shadow plus window dropouts
  int rows = 0;
  /// The middle row, for the plot: depth (m, 0 = no return) per column.
  std::vector<double> gt_row, shadow_row, full_row;
  int box_left_u = 0;
};

/// Depth levels of a real Kinect frame in one depth bin.
struct RealLevelBin {
  double z_lo = 0, z_hi = 0;
  double z_median = 0;  ///< m, of the bin's pixels
  int pixels = 0, levels = 0;
  double spacing = 0;       ///< m, median gap between neighbouring distinct depths
  double step_formula = 0;  ///< m, median of z^2 / (8 f b) at the same gaps
  double implied_fb = 0;    ///< px m, the f b that would give the measured gaps
};

struct NoiseValidation {
  SensorModel sensor;
  NoiseConfig noise;
  double fb = 0;  ///< focal * baseline at the matching resolution
  std::vector<PlaneMeasurement> planes;
  std::vector<TiltMeasurement> tilts;
  std::vector<ShadowMeasurement> shadows;
  std::string real_file;
  std::vector<RealLevelBin> real_levels;
  std::vector<NoiseCriterion> criteria;
  std::vector<float> step_edge_depth;  ///< every stage, VGA, for a picture
  bool all_passed() const;
};

/// Runs every target (a few seconds).
NoiseValidation validate_noise(int threads);

/// report.json of `kinsim validate-noise` (and golden/noise_validation.json): every criterion,
/// the per-target figures and the noise parameters.
nlohmann::json noise_validation_report(const NoiseValidation& validation);

/// `kinsim validate-noise`: where the report goes.
struct ValidateNoiseOptions {
  std::string out = "out/validate-noise";
  std::string golden;  ///< also write report.json here
  int threads = 0;
};

/// Measures, writes OUT/report.json, report.md and the plots, prints the table; throws when a
/// criterion fails.
void run_validate_noise(const ValidateNoiseOptions& options);

}  // namespace kinsim::harness
