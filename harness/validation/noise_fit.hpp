#pragma once
/// kinsim noise fit: the noise model's free parameters fitted to a user's own real Kinect
/// frames, each holding a large plane, by minimising the validate-real mismatch (sigma per
/// depth band, residual autocorrelation, normal angles) over them. The result is a profile a
/// scene names with `noise: {profile: FILE}`.

#include <functional>
#include <string>
#include <vector>

#include "harness/validation/real_validation.hpp"
#include "render/sensor/noise_config.hpp"

namespace kinsim::harness {

/// One free parameter: how to read and set it in a config, and the range it is searched in.
/// Searched on a log scale (every parameter is a positive scale); an integer one (`step` > 0)
/// moves by whole steps instead.
struct FreeParameter {
  std::string name;
  std::function<double(const NoiseConfig&)> get;
  std::function<void(NoiseConfig&, double)> set;
  double lo, hi;
  double step = 0;
};

/// The parameters fitted for a model: noise scale, correlation, distortion amplitude and scale.
std::vector<FreeParameter> free_parameters(NoiseConfig::Model model);

struct NoiseFitOptions {
  RealValidationOptions validation;
  int rounds = 4;  ///< coordinate-descent sweeps; each halves the step (in log scale)
  /// Called after each evaluation with the evaluation count and the best loss so far.
  std::function<void(int, double)> progress;
};

struct NoiseFit {
  NoiseConfig start, fitted;
  double start_loss = 0, fitted_loss = 0;
  int evaluations = 0;
  std::vector<std::string> files;
};

/// Fits `start`'s free parameters to the frames; throws RealFrameError for a frame that cannot
/// be used (no plane, unorganized, all NaN), naming it.
NoiseFit fit_noise(const std::vector<std::string>& files, const NoiseConfig& start,
                   const NoiseFitOptions& options);

}  // namespace kinsim::harness
