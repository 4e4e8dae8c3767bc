/// kinsim experiment NAME --out DIR [--full] [--seed S] [--threads N]

#include <memory>
#include <string>

#include "apps/kinsim/commands.hpp"
#include "harness/experiments/experiment.hpp"

namespace kinsim::cli {

void add_experiment_command(CLI::App& app) {
  auto args = std::make_shared<ExperimentRunOptions>();
  std::string help =
      "Run one of the seeds' experiments on rendered data; writes DIR/result.json, "
      "result.md and plots. Experiments:";
  for (const auto& e : experiments()) help += std::string("\n  ") + e.name + ": " + e.summary;
  auto* cmd = app.add_subcommand("experiment", help);
  cmd->add_option("name", args->name, "Experiment name")->required();
  cmd->add_option("--out", args->out, "Output directory (default out/experiment/NAME)");
  cmd->add_flag("--full", args->full, "Run the whole protocol instead of the default subset");
  cmd->add_option("--seed", args->seed, "Seed of every random draw")->capture_default_str();
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", args->quiet, "No progress lines");
  cmd->callback([args] { run_experiment(*args); });
}

}  // namespace kinsim::cli
