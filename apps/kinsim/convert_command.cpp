/// kinsim convert: a mesh (any assimp format, glTF through tinygltf) to a coloured point cloud.

#include <memory>

#include "apps/kinsim/commands.hpp"
#include "harness/tools/scene_tools.hpp"

namespace kinsim::cli {

void add_convert_command(CLI::App& app) {
  auto a = std::make_shared<ConvertOptions>();
  CLI::App* cmd = app.add_subcommand(
      "convert", "Mesh to point cloud: vertices with texture colour, or --sample N surface points");
  cmd->add_option("input", a->in, "Mesh file (OBJ, PLY, STL, glTF, FBX, ... )")->required();
  cmd->add_option("output", a->out, "Output .pcd or .ply")->required();
  cmd->add_option("--sample", a->sample,
                  "Sample N points uniformly over the surface (area-weighted)");
  cmd->add_option("--seed", a->seed, "Seed for --sample");
  cmd->callback([a] { run_convert(*a); });
}

}  // namespace kinsim::cli
