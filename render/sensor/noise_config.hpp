#pragma once
/// Which sensor noise model a scene asks for, and each stage's parameters. `none` gives the
/// ideal ray-cast sensor; `kinect` the structured-light Kinect v1 simulated from its physics
/// (dot pattern, IR image, window matching); `kinect-fast` per-pixel stages with a correlated
/// error field in its place (docs/noise-model.md). Every default names its source.

#include <cstdint>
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
  /// Width (matching pixels) of the box window the per-pixel deviates are averaged over, as a
  /// window matcher averages its error over the window it correlates; 1 keeps them white. The
  /// averaged field is rescaled to unit variance, so sigma_z keeps its meaning.
  int correlation_px = 1;
};

/// The projector's dot pattern (`kinect`): a fixed pseudo-random field of laser dots in 3x3
/// tiles, each with a brighter registration dot at its centre (Freedman et al., US 2010/0118123;
/// the tiled layout as imaged by Konolige & Mihelich, ROS kinect_calibration). Positions are in
/// projector pixels, which match the 640 px IR camera's.
struct SpecklePatternConfig {
  /// The device: its pattern and its disparity distortion. Frames of one device share it.
  std::uint64_t device_seed = 1;
  double dot_density = 0.12;       ///< dots per projector pixel (~37k dots over 640x480)
  double dot_sigma_px = 0.65;      ///< Gaussian radius of one imaged dot
  double registration_gain = 3.0;  ///< brightness of the tiles' centre dots over the others
};

/// The IR image the camera sees, in units of the irradiance a white surface facing the
/// projector at 1 m receives from a dot's peak. A surface's signal is
/// reflectance * cos(incidence at the projector) / distance^2 (Lambertian), plus ambient IR,
/// times laser speckle (the projector's coherent light on a rough surface: a multiplicative
/// grain of contrast speckle_contrast, Goodman 2007, that the reference recording does not
/// share, and that stays put while neither camera nor surface moves); sensor noise has variance
/// read_noise^2 + shot_noise^2 * signal (photon shot noise), new in every frame.
struct IrImageConfig {
  double ambient = 0.02;  ///< ambient IR reflected by a white surface, indoors
  /// Standard deviation / mean of the speckle grain, averaged over a pixel: `kinsim noise fit`
  /// on tests/data/kinect_grabber_332395.pcd over 4 simulated devices gives 0.106 (from 0.3).
  double speckle_contrast = 0.1;
  double read_noise = 0.002;   ///< electronic noise floor
  double shot_noise = 0.02;    ///< shot-noise gain
  double blur_sigma_px = 0.5;  ///< the IR camera's optics and binning, Gaussian, px
};
// Where a scene gives an object no `ir_reflectance`, a surface reflects its colour's luma
// (Rec. 601 on the 8-bit values): black surfaces return nothing, as on a Kinect.

/// Window correlation against the reference pattern recorded at reference_depth (Khoshelham &
/// Elberink 2012): zero-mean normalized cross-correlation over a window_px square, integer
/// search, then a parabola through the peak refined to 1/quantization.steps_per_px px.
struct MatcherConfig {
  int window_px = 9;             ///< 9x9 (ROS kinect_calibration technical notes)
  double reference_depth = 1.0;  ///< m, the depth of the factory reference plane
  /// Integer disparities searched beyond those present in each pixel's window (the sensor
  /// searches its whole range; a match farther than this from every surface in the window
  /// does not happen on a pseudo-random pattern, so it is not searched for).
  int search_margin_px = 3;
  double min_score = 0.55;  ///< correlation a match needs (peak score test)
  /// The best correlation away from the peak (> 1 px off) must stay below uniqueness x peak.
  double uniqueness = 0.97;
  /// Minimum contrast of the window: its intensity standard deviation in signal units.
  double min_contrast = 0.001;
};

/// A device's low-frequency disparity error: the reference pattern was recorded through optics
/// that no longer match the live image exactly (Smisek et al. 2011; Herrera et al. 2012's
/// disparity distortion D(u, v); Teichman et al. 2013, CLAMS). A smooth seeded field of RMS
/// amplitude_px (disparity px) and correlation length scale_px (matching px).
struct DisparityDistortionConfig {
  bool enabled = true;
  double amplitude_px = 0.1;
  double scale_px = 64.0;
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
  enum class Model { kNone, kKinect, kKinectFast };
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
  // `kinect` only:
  SpecklePatternConfig pattern;
  IrImageConfig ir;
  MatcherConfig matcher;
  // both Kinect models:
  DisparityDistortionConfig distortion;
  /// The profile file the parameters came from (`kinsim noise fit`), empty for a preset.
  std::string profile;

  /// The preset it came from, where that is not the model's own name (kinect-white).
  std::string preset_name;

  /// "none", "kinect", "kinect-fast" or "kinect-white" (documented defaults); nullopt for an
  /// unknown name.
  static std::optional<NoiseConfig> preset(std::string_view name);
  bool enabled() const { return model != Model::kNone; }
  /// Empty when the parameters are usable, else the reason they are not.
  std::string validate() const;
};

const char* noise_model_name(NoiseConfig::Model model);
/// The name a user knows the config by: its preset's (kinect-white) or its model's.
std::string noise_name(const NoiseConfig& config);
const char* lateral_method_name(LateralJitterConfig::Method method);

}  // namespace kinsim
