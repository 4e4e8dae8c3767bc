#include "harness/validation/noise_fit.hpp"

#include <algorithm>
#include <cmath>

namespace kinsim::harness {

/// A real-valued parameter at `field` of the config.
template <typename Field>
FreeParameter real(const char* name, Field field, double lo, double hi) {
  return {name,
          [field](const NoiseConfig& c) {
            NoiseConfig copy = c;
            return field(copy);
          },
          [field](NoiseConfig& c, double v) { field(c) = v; }, lo, hi};
}

std::vector<FreeParameter> free_parameters(NoiseConfig::Model model) {
  std::vector<FreeParameter> p = {
      real(
          "distortion.amplitude_px",
          [](NoiseConfig& c) -> double& { return c.distortion.amplitude_px; }, 0.002, 0.5),
      real(
          "distortion.scale_px", [](NoiseConfig& c) -> double& { return c.distortion.scale_px; }, 8,
          400),
  };
  if (model == NoiseConfig::Model::kKinect) {
    p.push_back(real(
        "ir.speckle_contrast", [](NoiseConfig& c) -> double& { return c.ir.speckle_contrast; },
        0.01, 1.5));
    p.push_back(real(
        "ir.shot_noise", [](NoiseConfig& c) -> double& { return c.ir.shot_noise; }, 0.002, 1.0));
    p.push_back(real(
        "ir.read_noise", [](NoiseConfig& c) -> double& { return c.ir.read_noise; }, 1e-4, 0.1));
    p.push_back(real(
        "ir.blur_sigma_px", [](NoiseConfig& c) -> double& { return c.ir.blur_sigma_px; }, 0.2,
        2.0));
  } else {
    p.push_back(real(
        "axial.base", [](NoiseConfig& c) -> double& { return c.axial.base; }, 1e-5, 0.02));
    p.push_back(real(
        "axial.quadratic", [](NoiseConfig& c) -> double& { return c.axial.quadratic; }, 1e-5,
        0.05));
    p.push_back({"axial.correlation_px",
                 [](const NoiseConfig& c) { return double(c.axial.correlation_px); },
                 [](NoiseConfig& c, double v) { c.axial.correlation_px = int(std::lround(v)); }, 1,
                 31, /*step=*/2});
  }
  return p;
}

namespace {

/// The loss of one configuration over every frame.
double loss_of(const std::vector<RealFrameTarget>& targets, const NoiseConfig& c) {
  double loss = 0;
  for (const RealFrameTarget& t : targets) loss += real_frame_loss(t.compare(c));
  return loss;
}

/// `c` with parameter `p` set to `value`, clamped to its range.
NoiseConfig with_value(NoiseConfig c, const FreeParameter& p, double value) {
  p.set(c, std::clamp(value, p.lo, p.hi));
  return c;
}

}  // namespace

NoiseFit fit_noise(const std::vector<std::string>& files, const NoiseConfig& start,
                   const NoiseFitOptions& options) {
  NoiseFit fit;
  fit.files = files;
  fit.start = fit.fitted = start;
  std::vector<RealFrameTarget> targets;
  for (const std::string& f : files) targets.emplace_back(f, options.validation);
  double best = loss_of(targets, start);
  fit.start_loss = best;
  fit.evaluations = 1;
  const std::vector<FreeParameter> parameters = free_parameters(start.model);
  // Coordinate descent on a log scale: each parameter tries a step up and down, keeps what
  // lowers the loss, and the step shrinks each sweep (x2, x1.41, x1.19, ...).
  double step = std::log(2.0);
  for (int round = 0; round < options.rounds; ++round, step /= 2) {
    for (const FreeParameter& p : parameters) {
      for (double direction : {1.0, -1.0}) {
        const double current = p.get(fit.fitted);
        const double next =
            p.step > 0 ? current + direction * p.step : current * std::exp(direction * step);
        const NoiseConfig candidate = with_value(fit.fitted, p, next);
        if (p.get(candidate) == current) continue;
        const double loss = loss_of(targets, candidate);
        ++fit.evaluations;
        if (loss < best) best = loss, fit.fitted = candidate;
        if (options.progress) options.progress(fit.evaluations, best);
      }
    }
  }
  fit.fitted_loss = best;
  return fit;
}

}  // namespace kinsim::harness
