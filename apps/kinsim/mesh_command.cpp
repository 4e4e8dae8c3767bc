/// kinsim mesh: one instance of a seeded generator to a mesh file other tools open.

#include <memory>
#include <string>

#include "apps/kinsim/commands.hpp"
#include "harness/tools/scene_tools.hpp"
#include "procedural/procedural_model.hpp"

namespace kinsim::cli {

void add_mesh_command(CLI::App& app) {
  auto a = std::make_shared<MeshOptions>();
  std::string names;
  for (const auto& n : procedural::generator_names()) names += (names.empty() ? "" : "|") + n;
  CLI::App* cmd = app.add_subcommand("mesh", "Export one seeded instance of a generator (" + names +
                                                 ") as .glb, .gltf, .obj or .ply");
  cmd->add_option("generator", a->generator, names)->required();
  cmd->add_option("output", a->out, "Output .glb, .gltf, .obj or .ply")->required();
  cmd->add_option("--seed", a->seed, "Instance to draw (same seed, same mesh)");
  cmd->callback([a] { run_mesh(*a); });
}

}  // namespace kinsim::cli
