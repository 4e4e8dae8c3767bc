/// kinsim render: a scene to a folder of frames.

#include <cstdio>
#include <memory>

#include "common/atomic_file.hpp"
#include "harness/progress.hpp"
#include "harness/scene_overrides.hpp"
#include "harness/tools/scene_tools.hpp"
#include "harness/usage.hpp"
#include "render/sequence/sequence_renderer.hpp"
#include "render/sequence/sequence_writer.hpp"

namespace kinsim::harness {

namespace {

CastStrategy parse_strategy(const std::string& s) {
  if (s == "instanced") return CastStrategy::kInstanced;
  if (s == "flattened") return CastStrategy::kFlattened;
  throw UsageError("--strategy: expected instanced or flattened, got '" + s + "'");
}

OutputLayout parse_layout(const std::string& s) {
  for (OutputLayout l : {OutputLayout::kKinsim, OutputLayout::kTum, OutputLayout::kRosbag})
    if (s == layout_name(l)) return l;
  throw UsageError("--layout: expected kinsim, tum or rosbag, got '" + s + "'");
}

}  // namespace

void run_render(const RenderCommandOptions& a) {
  SceneSpec spec = a.scene.load();
  OutputOptions out;
  out.threads = a.threads;
  out.previews = !a.no_preview;
  out.layout = parse_layout(a.layout);
  if (a.viewpoint == "world")
    out.viewpoint = ViewpointConvention::kWorld;
  else if (a.viewpoint != "sensor")
    throw UsageError("--viewpoint: expected sensor or world, got '" + a.viewpoint + "'");

  // Everything that can fail on bad input happens before the first file is written.
  SequenceRenderer renderer(spec, RenderOptions{a.threads, parse_strategy(a.strategy)});
  for (const std::string& w : renderer.warnings())
    std::fprintf(stderr, "kinsim: warning: %s\n", w.c_str());

  SequenceWriter writer(a.out, renderer.spec(), renderer.world(), out, command_line());
  remove_stale_temporaries(a.out);  // what a killed earlier render into this folder left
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

}  // namespace kinsim::harness
