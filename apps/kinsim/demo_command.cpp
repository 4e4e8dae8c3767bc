/// kinsim demo: the default scene rendered into a folder a person can browse.

#include <memory>

#include "apps/kinsim/commands.hpp"
#include "harness/tools/scene_tools.hpp"

namespace kinsim::cli {

void add_demo_command(CLI::App& app) {
  auto a = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand("demo", "Render and analyse the default scene into out/demo/");
  cmd->add_option("--out", a->out, "Output folder");
  cmd->add_option("--threads", a->threads, "Threads (0 = all cores)");
  cmd->callback([a] {
    run_demo(*a);
    run_online_demo(*a);
  });
}

}  // namespace kinsim::cli
