#pragma once
/// kinsim validate-real: compares the simulated Kinect noise with real Kinect v1 frames. Each
/// real organized frame's dominant plane is fitted (RANSAC), the same plane is rendered by
/// kinsim at the same camera-frame pose with a noise configuration, and both are measured alike
/// on the real plane's pixels, per 0.1 m depth band: residual sigma to the band's own plane,
/// depth-level spacing, PCA normal angles at 1, 2 and 3 cm, and the residual's autocorrelation
/// along rows and columns. The structure of real Kinect error this targets is described by
/// Khoshelham & Elberink 2012, Smisek et al. 2011, Herrera et al. 2012 and Teichman et al. 2013.

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/cloud/organized_cloud.hpp"
#include "harness/validation/real_frame_plane.hpp"
#include "render/frame/frame.hpp"
#include "render/sensor/noise_config.hpp"
#include "render/sensor/sensor_model.hpp"

namespace kinsim {
class SequenceRenderer;
}

namespace kinsim::harness {

/// A real frame that cannot be validated: the message names the file and the cause.
class RealFrameError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The normal radii (m) of the protocol.
inline constexpr std::array<double, 3> kNormalRadii = {0.01, 0.02, 0.03};
/// Autocorrelation lags 1..kMaxLag px.
inline constexpr int kMaxLag = 32;

struct RealValidationOptions {
  std::uint64_t seed = 1;   ///< RANSAC and noise
  int threads = 0;          ///< 0: all cores; results do not depend on it
  double band_width = 0.1;  ///< m
  /// Normals are estimated on every stride-th pixel of each row and column of a band (the
  /// neighbourhoods still use every pixel): the median angle needs no more.
  int normal_stride = 2;
  /// The simulated figures are the mean over this many devices (pattern.device_seed, device_seed
  /// + 1, ...; each with its own noise seed): a real frame comes from some device whose pattern
  /// and distortion are unknown, so it is compared with what the model's devices give on
  /// average, not with one random device.
  int devices = 4;
  PlaneFitOptions plane;
};

/// Statistics of one depth band of one frame (lengths in m, angles in degrees).
struct BandStatistics {
  int count = 0;
  double sigma = NAN;    ///< MAD x 1.4826 of the point-to-plane residual to the band's plane
  double spacing = NAN;  ///< median gap between consecutive distinct depths (seen >= 20 x)
  int levels = 0;        ///< distinct depths seen >= 20 times
  std::array<double, 3> normal_angle{NAN, NAN, NAN};  ///< median, at kNormalRadii
  std::vector<double> acf_rows, acf_cols;             ///< lags 1..kMaxLag
};

/// Pass/fail of one band's own criteria, and the ratios the frame verdicts combine.
struct BandComparison {
  double z_lo = 0, z_hi = 0;
  BandStatistics real, sim;
  double sigma_ratio = NAN;  ///< sim / real
  double angle_ratio = NAN;  ///< sim / real at 3 cm
  bool spacing_ok = false;   ///< within 10% or 1 mm of real
};

/// The tolerances of the protocol, applied over a frame's bands.
struct FrameVerdicts {
  double sigma_median_deviation = NAN;                      ///< median |sigma ratio - 1|, <= 0.2
  double sigma_worst_deviation = NAN;                       ///< max |sigma ratio - 1|, <= 0.4
  double angle_ratio_median = NAN;                          ///< 3 cm, in [0.75, 1.33]
  std::array<double, 3> acf_row_difference{NAN, NAN, NAN};  ///< median |sim - real| at 1, 8, 32
  int spacing_failures = 0;
  bool sigma = false, angle = false, acf = false, spacing = false;
  bool passed() const { return sigma && angle && acf && spacing; }
};

struct FrameComparison {
  std::string file;
  int width = 0, height = 0;
  PlaneFit plane;
  int mask_pixels = 0;
  std::array<int, 3> plane_color{0, 0, 0};  ///< the real plane's mean colour, given to the sim
  std::vector<BandComparison> bands;
  FrameVerdicts verdicts;
};

struct RealValidation {
  std::string noise_name;
  NoiseConfig noise;
  RealValidationOptions options;
  std::string command;
  std::vector<FrameComparison> frames;
  bool passed() const;
};

/// A real frame prepared once: its plane, mask and statistics, and the noise-free render of
/// the same plane. compare() applies any noise configuration to that render and measures it,
/// so a fit over noise parameters re-renders nothing.
class RealFrameTarget {
 public:
  /// Reads and checks the frame (organized, not all NaN, VGA or QVGA, a large plane within
  /// the simulated sensor's 0.5-4.5 m range); throws RealFrameError naming `file` and the cause.
  RealFrameTarget(const std::string& file, const RealValidationOptions& options);
  ~RealFrameTarget();
  RealFrameTarget(RealFrameTarget&&) noexcept;

  /// The real bands against the noisy render's, the simulated figures averaged over
  /// options.devices devices.
  FrameComparison compare(const NoiseConfig& noise) const;
  const FramePlane& plane() const { return plane_; }
  const Frame& clean() const { return clean_; }
  const std::vector<std::uint8_t>& sim_mask() const { return sim_mask_; }
  /// The real plane's mean colour, which the simulated plane takes.
  const std::array<int, 3>& color() const { return color_; }

 private:
  /// The bands' figures on the render with `noise` as the device-th device gives it.
  std::vector<BandStatistics> simulate(const NoiseConfig& noise, int device) const;

  std::string file_;
  RealValidationOptions options_;
  core::OrganizedCloud real_;  ///< masked: NaN off the plane
  FramePlane plane_;
  std::vector<BandStatistics> real_bands_;
  std::vector<int> band_index_;  ///< per band slot, z_lo / band_width
  std::unique_ptr<SequenceRenderer> renderer_;
  Frame clean_;
  std::vector<std::uint8_t> sim_mask_;  ///< the real mask on the simulated sensor's pixels
  std::array<int, 3> color_{180, 180, 180};
};

// --- the protocol's steps, each usable alone ---

/// The points of `cloud` in the mask, NaN elsewhere.
core::OrganizedCloud masked_cloud(const core::OrganizedCloud& cloud,
                                  const std::vector<std::uint8_t>& mask);

/// The real frame's pixel mask (width x height, under the frame's own intrinsics) on the
/// pixels of `sensor`: a sensor pixel is in it when its ray falls on a real mask pixel. The
/// real frames' registered intrinsics (f = 525 px in PCL's OpenNI grabber) differ from the
/// Kinect's IR camera (580 px), so the same surface lies on different pixels.
std::vector<std::uint8_t> mask_on_sensor(const std::vector<std::uint8_t>& mask, int width,
                                         int height, const core::Intrinsics& intrinsics,
                                         const SensorModel& sensor);

/// Pixels per depth band: entry k holds the valid pixels with floor(z / width) == k.
std::vector<std::vector<int>> depth_bands(const core::OrganizedCloud& cloud, double band_width);

/// Least points a band needs: 2000 at 640 px wide, 500 at 320 (scaled by area).
int min_band_points(int width);

/// Signed point-to-plane distance of each pixel of `pixels` to their own least-squares plane,
/// as an image (NaN off the band).
std::vector<float> band_residual_image(const core::OrganizedCloud& cloud,
                                       const std::vector<int>& pixels, PlaneFit* plane = nullptr);

/// MAD x 1.4826 of the finite values.
double robust_sigma(const std::vector<float>& values);

/// Median gap (m) between consecutive distinct depths (on a 0.01 mm grid) seen >= min_count.
double level_spacing(const std::vector<double>& depths, int min_count, int* levels = nullptr);

/// Autocorrelation of a residual image (NaN = off the band) at lags 1..max_lag along rows
/// (du = 1) or columns (dv = 1): the mean over pairs of band pixels lag apart of
/// (r_i - m)(r_j - m), divided by the variance of the band's residuals; m their mean. NaN at
/// a lag with fewer pairs than a tenth of the band's pixels.
std::vector<double> residual_autocorrelation(const std::vector<float>& residual, int width,
                                             int height, bool along_rows, int max_lag);

/// Median angle (degrees) between the PCA normals (exact method, organized search) at
/// `radius` of every stride-th pixel of `pixels` and `plane_normal`.
double median_normal_angle(const core::OrganizedCloud& cloud, const std::vector<int>& pixels,
                           double radius, const Eigen::Vector3d& plane_normal, int stride,
                           int threads);

/// Every statistic of one band.
BandStatistics measure_band(const core::OrganizedCloud& cloud, const std::vector<int>& pixels,
                            const Eigen::Vector3d& plane_normal,
                            const RealValidationOptions& options);

/// Compares the bands of two frames and applies the tolerances.
FrameVerdicts frame_verdicts(const std::vector<BandComparison>& bands);

/// Validates one frame with `noise` (a RealFrameTarget made and compared once).
FrameComparison validate_real_frame(const std::string& file, const NoiseConfig& noise,
                                    const RealValidationOptions& options);

/// Validates every frame; `noise_name` is recorded in the result.
RealValidation validate_real(const std::vector<std::string>& files, const NoiseConfig& noise,
                             const std::string& noise_name, const RealValidationOptions& options);

/// A scalar mismatch for fitting noise parameters, summed over bands: log(sigma ratio)^2 +
/// the squared row and column autocorrelation differences at lags 1, 8 and 32 + log(3 cm normal
/// angle ratio)^2. 0 for identical statistics. Lags not measurable on the real band are left
/// out; a band the simulation misses costs a fixed penalty.
double real_frame_loss(const FrameComparison& frame);
double real_validation_loss(const RealValidation& validation);

/// result.json: per frame and band every statistic and verdict, the noise configuration and
/// the command line.
nlohmann::json real_validation_json(const RealValidation& validation);

}  // namespace kinsim::harness
