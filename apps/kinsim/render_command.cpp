/// kinsim render: a scene to a folder of frames.

#include <cstdio>
#include <memory>

#include "apps/kinsim/cli_options.hpp"
#include "apps/kinsim/commands.hpp"
#include "harness/progress.hpp"
#include "harness/scene_overrides.hpp"
#include "render/sequence/sequence_renderer.hpp"
#include "render/sequence/sequence_writer.hpp"

namespace kinsim::cli {

namespace {

struct RenderArgs {
  SceneOverrides scene;
  std::string out;
  int threads = 0;
  std::string layout = "kinsim";
  std::string viewpoint = "sensor";
  std::string strategy = "instanced";
  bool no_preview = false;
};

CastStrategy parse_strategy(const std::string& s) {
  if (s == "instanced") return CastStrategy::kInstanced;
  if (s == "flattened") return CastStrategy::kFlattened;
  throw UsageError("--strategy: expected instanced or flattened, got '" + s + "'");
}

void run_render(const RenderArgs& a) {
  SceneSpec spec = a.scene.load();
  OutputOptions out;
  out.threads = a.threads;
  out.previews = !a.no_preview;
  if (a.layout == "tum")
    out.layout = OutputLayout::kTum;
  else if (a.layout != "kinsim")
    throw UsageError("--layout: expected kinsim or tum, got '" + a.layout + "'");
  if (a.viewpoint == "world")
    out.viewpoint = ViewpointConvention::kWorld;
  else if (a.viewpoint != "sensor")
    throw UsageError("--viewpoint: expected sensor or world, got '" + a.viewpoint + "'");

  // Everything that can fail on bad input happens before the first file is written.
  SequenceRenderer renderer(spec, RenderOptions{a.threads, parse_strategy(a.strategy)});
  for (const std::string& w : renderer.warnings())
    std::fprintf(stderr, "kinsim: warning: %s\n", w.c_str());

  SequenceWriter writer(a.out, renderer.spec(), renderer.world(), out, command_line());
  Progress progress("render", spec.frames, "frames");
  for (int i = 0; i < spec.frames; ++i) {
    writer.write(renderer.render(i));
    progress.step(i + 1);
  }
  writer.finish();
  progress.finish();
  std::printf("rendered %d frames (%dx%d, %s) to %s\n", spec.frames, spec.sensor.width,
              spec.sensor.height, spec.file.c_str(), a.out.c_str());
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a scene into organized clouds, depth, labels and motion");
  cmd->add_option("scene", args->scene.scene,
                  "Scene YAML file (default: the built-in default scene)");
  cmd->add_option("--out", args->out, "Output folder")->required();
  add_scene_overrides(cmd, args->scene);
  cmd->add_option("--threads", args->threads,
                  "Threads (0 = all cores); output does not depend on it");
  cmd->add_option("--layout", args->layout,
                  "kinsim (PCD, PNG, EXR, labels, motion) or tum (TUM RGB-D)");
  cmd->add_option("--viewpoint", args->viewpoint,
                  "PCD VIEWPOINT: sensor (identity, the optical frame's own, as OpenNI) or world "
                  "(camera pose)");
  cmd->add_option("--strategy", args->strategy, "Embree scene update: instanced or flattened");
  cmd->add_flag("--no-preview", args->no_preview, "Skip preview/ pictures");
  cmd->callback([args] { run_render(*args); });
}

}  // namespace kinsim::cli
