#pragma once
/// The command-line binding of the harness's plain option structs.

#include <CLI/CLI.hpp>

#include "harness/motion_run_options.hpp"
#include "harness/scene_overrides.hpp"

namespace kinsim::cli {

/// Adds --sensor, --frames, --seed, --noise to `cmd` (the positional SCENE separately).
void add_scene_overrides(CLI::App* cmd, harness::SceneOverrides& o);

/// Adds --sigma-factor, --step-factor, --fb, --angle, --max-curvature, --baseline,
/// --shadow-margin, --no-appear-vanish, --search, --min-neighbours,
/// --min-region, --normals, --normal-radius, --normal-window.
void add_motion_options(CLI::App* cmd, harness::MotionRunOptions& o);

}  // namespace kinsim::cli
