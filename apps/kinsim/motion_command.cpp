/// `kinsim motion PREV.pcd CUR.pcd --out DIR`: motion between two organized frames of a static
/// sensor → DIR/mask.png, DIR/regions.json, DIR/moving.pcd (and DIR/preview.png for people).

#include <memory>

#include "apps/kinsim/cli_options.hpp"
#include "apps/kinsim/commands.hpp"
#include "harness/tools/cloud_tools.hpp"

namespace kinsim::cli {

void add_motion_command(CLI::App& app) {
  auto a = std::make_shared<MotionPairOptions>();
  CLI::App* cmd = app.add_subcommand(
      "motion", "Moving pixels, regions and points between two organized frames (static sensor)");
  cmd->add_option("previous", a->prev, "Previous frame, organized .pcd")->required();
  cmd->add_option("current", a->cur, "Current frame, organized .pcd of the same size")->required();
  cmd->add_option("--out", a->out, "Output folder")->required();
  add_motion_options(cmd, a->options);
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->callback([a] { run_motion(*a); });
}

}  // namespace kinsim::cli
