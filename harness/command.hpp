#pragma once
/// What every subcommand shares: registration with the CLI, and the one-line error.

#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

namespace kinsim::cli {

/// A user-facing failure: main prints "kinsim: <what>" and exits 1.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The command line as typed, recorded in manifests.
const std::string& command_line();
void set_command_line(int argc, char** argv);

void add_render_command(CLI::App& app);
void add_convert_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_demo_command(CLI::App& app);
void add_validate_noise_command(CLI::App& app);
void add_validate_real_command(CLI::App& app);
void add_noise_command(CLI::App& app);
void add_normals_command(CLI::App& app);
void add_describe_command(CLI::App& app);
void add_mesh_command(CLI::App& app);
void add_dataset_command(CLI::App& app);
void add_motion_command(CLI::App& app);
void add_validate_motion_command(CLI::App& app);
void add_experiment_command(CLI::App& app);
void add_golden_command(CLI::App& app);
void add_train_command(CLI::App& app);
void add_classify_command(CLI::App& app);
void add_recognize_command(CLI::App& app);

}  // namespace kinsim::cli
