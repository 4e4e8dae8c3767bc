/// kinsim validate-noise: measures the Kinect noise model against the literature and a real
/// Kinect frame; writes report.json, report.md and plots; exits non-zero if a criterion fails.

#include <memory>

#include "apps/kinsim/commands.hpp"
#include "harness/validation/noise_validation.hpp"

namespace kinsim::cli {

void add_validate_noise_command(CLI::App& app) {
  auto a = std::make_shared<ValidateNoiseOptions>();
  CLI::App* cmd = app.add_subcommand(
      "validate-noise", "Measure the Kinect noise model against the literature and a real frame");
  cmd->add_option("--out", a->out, "Folder for report.json, report.md and plots");
  cmd->add_option("--golden", a->golden, "Also write report.json to this file");
  cmd->add_option("--threads", a->threads, "Threads (0 = all cores)");
  cmd->callback([a] { run_validate_noise(*a); });
}

}  // namespace kinsim::cli
