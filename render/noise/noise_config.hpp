#pragma once
/// Which sensor noise model a scene asks for, and each stage's parameters. `none` gives the
/// ideal ray-cast sensor; `kinect` the structured-light Kinect v1 (docs/noise-model.md).
/// Every default names its source.

#include <optional>
#include <string>
#include <string_view>

namespace kinsim {

/// Lateral noise: each pixel samples the scene at a jittered sub-pixel position.
struct LateralJitterConfig {
  enum class Method {
    /// Re-sample the clean cast on the tangent plane of the nearest pixel's surface: exact on
    /// planes, edges move in whole pixels. The cheap default.
    kResample,
    /// Trace the jittered rays again through the caster: exact everywhere, twice the rays.
    kRecast,
  };
  bool enabled = true;
  /// Gaussian sigma per axis, in pixels of the matching resolution (NoiseConfig::
  /// matching_width). 0.5 px: Handa et al. 2014 (ICL-NUIM) and their simkinect script;
  /// Nguyen et al. 2012 measured sigma_L ~ 0.8 px on edges.
  double sigma_px = 0.5;
  Method method = Method::kResample;
};

/// Baseline occlusion: a pixel returns depth only where the projector also sees the surface.
/// Geometry from SensorModel::baseline (BlenSor casts the same second ray).
struct ProjectorShadowConfig {
  bool enabled = true;
};

/// Axial noise, Nguyen, Izadi & Lovell 2012 (3DIMPVT), with z in m and theta in rad:
/// sigma_z = base + quadratic * (z - z_offset)^2 + angular / sqrt(z) * theta^2 / (pi/2 - theta)^2.
struct AxialNoiseConfig {
  bool enabled = true;
  double base = 0.0012;       ///< m
  double quadratic = 0.0019;  ///< m per m^2
  double z_offset = 0.4;      ///< m
  double angular = 0.0001;    ///< m * sqrt(m)
};

/// Disparity quantization: d = f * b / z rounded to 1 / steps_per_px px (Khoshelham &
/// Elberink 2012: 1/8 px), then depth rounded to depth_unit as OpenNI reports it (1 mm).
struct DisparityQuantizationConfig {
  bool enabled = true;
  double steps_per_px = 8.0;
  double depth_unit = 0.001;  ///< m; 0 keeps the exact lattice depth
};

/// No return beyond the range limits, at grazing incidence, and where the correlation window
/// straddles a depth jump or a hole (BlenSor's and simkinect's 9x9 window test).
struct DropoutConfig {
  bool enabled = true;
  bool range = true;  ///< drop depths outside [min_range, max_range] after noise
  /// Drop probability rises linearly from 0 at grazing_deg - grazing_ramp_deg to 1 at
  /// grazing_deg + grazing_ramp_deg (incidence from the viewing ray). Nguyen et al. 2012 fit
  /// their model up to ~70-80 deg, beyond which returns become sparse. 90 disables the test.
  double grazing_deg = 80.0;
  double grazing_ramp_deg = 5.0;
  /// Correlation window width in matching-resolution pixels: 9x9 (ROS kinect_calibration
  /// technical notes, simkinect). Odd; 1 disables the test.
  int window_px = 9;
  /// Keep a pixel when at least this fraction of its window is valid and on its surface
  /// (simkinect keeps a window with more than 1/1.2 of its dots valid). 0 disables the test.
  double min_consistent = 1.0 / 1.2;
  /// A window pixel is off the centre's surface when its disparity differs from the centre's
  /// tangent plane by more than this (px): half a pixel breaks the window's correlation.
  double jump_px = 0.5;
};

struct NoiseConfig {
  enum class Model { kNone, kKinect };
  Model model = Model::kNone;
  /// Width of the image the sensor matches its dot pattern on. A Kinect v1 computes disparity
  /// on its 640 px IR image and downsamples depth for QVGA, so a stream w px wide has
  /// disparity, lateral jitter and window sizes scaled by matching_width / w.
  int matching_width = 640;
  LateralJitterConfig lateral;
  ProjectorShadowConfig shadow;
  AxialNoiseConfig axial;
  DisparityQuantizationConfig quantization;
  DropoutConfig dropout;

  /// "none" or "kinect" (every stage on, documented defaults); nullopt for an unknown name.
  static std::optional<NoiseConfig> preset(std::string_view name);
  bool enabled() const { return model != Model::kNone; }
  /// Empty when the parameters are usable, else the reason they are not.
  std::string validate() const;
};

const char* noise_model_name(NoiseConfig::Model model);
const char* lateral_method_name(LateralJitterConfig::Method method);

}  // namespace kinsim
