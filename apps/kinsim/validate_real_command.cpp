/// kinsim validate-real: the simulated Kinect noise against real Kinect v1 frames, each holding
/// a large plane; writes result.json, result.md and plots; exits 1 outside the tolerances.

#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/kinsim/commands.hpp"
#include "harness/validation/real_validation.hpp"
#include "harness/validation/real_validation_report.hpp"
#include "render/scene/noise_loader.hpp"

namespace kinsim::cli {

namespace {

struct ValidateRealArgs {
  std::vector<std::string> frames;
  std::string out = "out/validate-real";
  std::string noise = "kinect";
  std::string noise_profile;
  std::uint64_t seed = 1;
  int threads = 0;
  int devices = RealValidationOptions{}.devices;
};

void run_validate_real(const ValidateRealArgs& a) {
  std::optional<NoiseConfig> noise = NoiseConfig::preset(a.noise);
  if (!noise) throw UsageError("validate-real: unknown noise preset '" + a.noise + "'");
  std::string noise_name = a.noise;
  if (!a.noise_profile.empty()) {
    noise = load_noise_profile(a.noise_profile);
    noise->profile = noise_name = a.noise_profile;
  }
  RealValidationOptions options;
  options.seed = options.plane.seed = a.seed;
  options.threads = a.threads;
  options.devices = a.devices;
  RealValidation r;
  try {
    r = validate_real(a.frames, *noise, noise_name, options);
  } catch (const RealFrameError& e) {
    throw UsageError(std::string("validate-real: ") + e.what());
  }
  r.command = command_line();
  write_real_validation_report(r, a.out);
  print_real_validation_table(r, stdout);
  std::printf("\nloss %.4f; report in %s/result.md\n", real_validation_loss(r), a.out.c_str());
  if (!r.passed())
    throw std::runtime_error("validate-real: outside the tolerances (see " + a.out + "/result.md)");
}

}  // namespace

void add_validate_real_command(CLI::App& app) {
  auto a = std::make_shared<ValidateRealArgs>();
  CLI::App* cmd = app.add_subcommand(
      "validate-real", "Compare the simulated noise with real Kinect frames holding a large plane");
  cmd->add_option("frames", a->frames, "Real organized Kinect frames (.pcd, 640x480 or 320x240)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "Folder for result.json, result.md and plots");
  cmd->add_option("--noise", a->noise, "Noise preset to simulate: kinect (default) or kinect-fast");
  cmd->add_option("--noise-profile", a->noise_profile,
                  "Noise profile to simulate instead (as `kinsim noise fit` writes it)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--seed", a->seed, "Seed of the plane fit and the noise");
  cmd->add_option("--devices", a->devices,
                  "Simulated devices whose mean figures are compared with the real frames")
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "Threads (0 = all cores)");
  cmd->callback([a] { run_validate_real(*a); });
}

}  // namespace kinsim::cli
