/// kinsim render: a scene to a folder of frames.

#include <memory>

#include "apps/kinsim/cli_options.hpp"
#include "apps/kinsim/commands.hpp"
#include "harness/tools/scene_tools.hpp"

namespace kinsim::cli {

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a scene into organized clouds, depth, labels and motion");
  cmd->add_option("scene", args->scene.scene,
                  "Scene YAML file (default: the built-in default scene)");
  cmd->add_option("--out", args->out, "Output folder")->required();
  add_scene_overrides(cmd, args->scene);
  cmd->add_option("--threads", args->threads,
                  "Threads (0 = all cores); output does not depend on it");
  cmd->add_option("--layout", args->layout,
                  "kinsim (PCD, PNG, EXR, labels, motion), tum (TUM RGB-D) or rosbag (one ROS 1 "
                  "bag, openni_launch's topics and tf)");
  cmd->add_option("--viewpoint", args->viewpoint,
                  "PCD VIEWPOINT: sensor (identity, the optical frame's own, as OpenNI) or world "
                  "(camera pose)");
  cmd->add_option("--strategy", args->strategy, "Embree scene update: instanced or flattened");
  cmd->add_flag("--no-preview", args->no_preview, "Skip preview/ pictures");
  cmd->callback([args] { run_render(*args); });
}

}  // namespace kinsim::cli
