/// kinsim demo: the default scene rendered into a folder a person can browse.

#include <cstdio>
#include <memory>

#include "harness/command.hpp"
#include "harness/scene_options.hpp"
#include "render/sequence/sequence_renderer.hpp"
#include "render/sequence/sequence_writer.hpp"

namespace kinsim::cli {

namespace {

struct DemoArgs {
  std::string out = "out/demo";
  int threads = 0;
};

void run_demo(const DemoArgs& a) {
  SceneOptions scene;  // the built-in default scene
  const SceneSpec spec = scene.load();
  SequenceRenderer renderer(spec, RenderOptions{a.threads});
  SequenceWriter writer(a.out, renderer.spec(), renderer.world(), OutputOptions{}, command_line());
  for (int i = 0; i < spec.frames; ++i) writer.write(renderer.render(i));
  writer.finish();
  std::printf("demo: rendered %d frames of %s into %s/\n", spec.frames, spec.file.c_str(),
              a.out.c_str());
  std::printf("  clouds (open with pcl_viewer): %s/cloud/000000.pcd ...\n", a.out.c_str());
  std::printf("  pictures: %s/preview/000000.png ... (depth | rgb | instances | motion)\n",
              a.out.c_str());
  std::printf("  index of every file with SHA-256: %s/manifest.json\n", a.out.c_str());
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto a = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand("demo", "Render and analyse the default scene into out/demo/");
  cmd->add_option("--out", a->out, "Output folder");
  cmd->add_option("--threads", a->threads, "Threads (0 = all cores)");
  cmd->callback([a] { run_demo(*a); });
}

}  // namespace kinsim::cli
