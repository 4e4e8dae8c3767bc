#pragma once
/// The kinsim subcommands: each *_command.cpp binds its options with CLI11 and calls one
/// harness or library function; main.cpp registers them from kCommands.

#include <CLI/CLI.hpp>

#include "harness/usage.hpp"

namespace kinsim::cli {

// Commands are thin bindings over the harness: its names read unqualified here.
using namespace kinsim::harness;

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

/// Every subcommand, in the order `kinsim --help` lists them.
inline constexpr void (*kCommands[])(CLI::App&) = {
    add_render_command,          add_convert_command,
    add_bench_command,           add_demo_command,
    add_validate_noise_command,  add_validate_real_command,
    add_noise_command,           add_normals_command,
    add_describe_command,        add_mesh_command,
    add_dataset_command,         add_motion_command,
    add_validate_motion_command, add_experiment_command,
    add_golden_command,          add_train_command,
    add_classify_command,        add_recognize_command,
};

}  // namespace kinsim::cli
