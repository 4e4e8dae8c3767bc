/// kinsim validate-motion: motion detection on the default sequence (noise on) against the
/// renderer's ground-truth mask; writes report.json and exits non-zero if a criterion fails.

#include <memory>

#include "apps/kinsim/cli_options.hpp"
#include "apps/kinsim/commands.hpp"
#include "harness/validation/motion_validation.hpp"

namespace kinsim::cli {

void add_validate_motion_command(CLI::App& app) {
  auto a = std::make_shared<ValidateMotionOptions>();
  CLI::App* cmd = app.add_subcommand(
      "validate-motion",
      "Motion detection on a rendered sequence against the ground-truth motion mask");
  cmd->add_option("scene", a->scene.scene, "Scene YAML (default: the built-in default scene)");
  add_scene_overrides(cmd, a->scene);
  add_motion_options(cmd, a->options);
  cmd->add_option("--out", a->out, "Folder for report.json");
  cmd->add_option("--golden", a->golden, "Also write report.json to this file");
  cmd->add_flag("--pictures", a->pictures,
                "Also write DIR/detected/N.png (green: detected and moving, red: detected only, "
                "yellow: missed) and DIR/normals/N.png");
  cmd->add_option("--threads", a->threads, "Threads (0 = all cores)");
  cmd->callback([a] { run_validate_motion(*a); });
}

}  // namespace kinsim::cli
