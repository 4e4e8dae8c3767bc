/// kinsim noise fit: a noise profile fitted to real Kinect frames of one device.

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "apps/kinsim/commands.hpp"
#include "common/atomic_file.hpp"
#include "harness/progress.hpp"
#include "harness/validation/noise_fit.hpp"
#include "render/scene/noise_loader.hpp"

namespace kinsim::cli {

namespace {

struct NoiseFitArgs {
  std::vector<std::string> frames;
  std::string out;
  std::string model = "kinect";
  std::uint64_t seed = 1;
  int rounds = 4;
  int threads = 0;
  int devices = RealValidationOptions{}.devices;
};

void run_noise_fit(const NoiseFitArgs& a) {
  const auto start = NoiseConfig::preset(a.model);
  if (!start || !start->enabled())
    throw UsageError("noise fit: --model must be kinect or kinect-fast, got '" + a.model + "'");
  if (a.rounds < 1 || a.rounds > 20) throw UsageError("noise fit: --rounds must be in 1..20");
  NoiseFitOptions options;
  options.validation.seed = options.validation.plane.seed = a.seed;
  options.validation.threads = a.threads;
  options.validation.devices = a.devices;
  options.rounds = a.rounds;
  // At most one evaluation up and one down per parameter per sweep, and the start.
  const long most = 1 + 2L * a.rounds * long(free_parameters(start->model).size());
  Progress progress("noise fit", most, "evaluations");
  options.progress = [&progress](int evaluations, double) { progress.step(evaluations); };
  NoiseFit fit;
  try {
    fit = fit_noise(a.frames, *start, options);
  } catch (const RealFrameError& e) {
    throw UsageError(std::string("noise fit: ") + e.what());
  }
  progress.finish();
  std::ostringstream comment;
  comment << "kinsim noise profile: " << a.model << " fitted by `" << command_line() << "`\n"
          << "frames:";
  for (const std::string& f : a.frames) comment << " " << f;
  comment << "\nvalidate-real loss " << fit.start_loss << " with the preset, " << fit.fitted_loss
          << " fitted (" << fit.evaluations << " evaluations)";
  write_file_atomic(a.out, noise_profile_yaml(fit.fitted, comment.str()));
  std::printf("loss %.4f -> %.4f in %d evaluations; profile %s\n", fit.start_loss, fit.fitted_loss,
              fit.evaluations, a.out.c_str());
}

}  // namespace

void add_noise_command(CLI::App& app) {
  CLI::App* noise = app.add_subcommand("noise", "Noise profiles fitted to real Kinect frames");
  noise->require_subcommand(1);
  auto a = std::make_shared<NoiseFitArgs>();
  CLI::App* fit = noise->add_subcommand(
      "fit", "Fit the noise model's free parameters to real frames, each holding a large plane");
  fit->add_option("frames", a->frames, "Real organized Kinect frames of one device (.pcd)")
      ->required()
      ->check(CLI::ExistingFile);
  fit->add_option("--out", a->out, "The profile to write (YAML)")->required();
  fit->add_option("--model", a->model, "Model to fit: kinect (default) or kinect-fast");
  fit->add_option("--rounds", a->rounds, "Coordinate-descent sweeps (default 4)");
  fit->add_option("--seed", a->seed, "Seed of the plane fit and the noise");
  fit->add_option("--devices", a->devices,
                  "Simulated devices whose mean figures are compared with the real frames")
      ->capture_default_str();
  fit->add_option("--threads", a->threads, "Threads (0 = all cores)");
  fit->callback([a] { run_noise_fit(*a); });
}

}  // namespace kinsim::cli
