/// kinsim demo: the default scene rendered into a folder a person can browse.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "common/stopwatch.hpp"
#include "harness/command.hpp"
#include "harness/motion_options.hpp"
#include "harness/motion_pictures.hpp"
#include "harness/motion_validation.hpp"
#include "harness/scene_options.hpp"
#include "render/io/png_io.hpp"
#include "render/sequence/sequence_renderer.hpp"
#include "render/sequence/sequence_writer.hpp"

namespace kinsim::cli {

namespace {

struct DemoArgs {
  std::string out = "out/demo";
  int threads = 0;
};

std::string frame_name(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "%06d.png", index);
  return name;
}

/// Renders the default sequence into the writer's layout and, on the same frames, runs normals
/// and motion detection, leaving a picture of each beside the rendered files.
void run_demo(const DemoArgs& a) {
  Stopwatch sw;
  SceneOptions scene;  // the built-in default scene
  const SceneSpec spec = scene.load();
  SequenceRenderer renderer(spec, RenderOptions{a.threads});
  SequenceWriter writer(a.out, renderer.spec(), renderer.world(), OutputOptions{}, command_line());
  const std::filesystem::path out(a.out);
  const float near = float(spec.sensor.min_range), far = float(spec.sensor.max_range);
  const MotionCliOptions defaults;  // as `kinsim validate-motion` runs without options
  MotionValidationOptions options;
  options.motion = defaults.motion;
  options.normals = defaults.normal_options(a.threads);
  options.threads = a.threads;
  const MotionValidation v = validate_motion(
      renderer, options,
      [&](const Frame& f, const core::NormalCloud& n, const core::MotionResult* detection) {
        writer.write(f);
        const std::string name = frame_name(f.index);
        const Picture normals = normals_picture(n.normals, f.width(), f.height());
        write_png_rgb8(out / "normals" / name, normals.width, normals.height, normals.rgb.data());
        if (!detection) return;
        const Picture motion = motion_truth_picture(f.depth, detection->mask, f.motion, f.width(),
                                                    f.height(), near, far);
        write_png_rgb8(out / "motion_detected" / name, motion.width, motion.height,
                       motion.rgb.data());
      });
  writer.finish();
  std::printf("demo: rendered %d frames of %s into %s/\n", spec.frames, spec.file.c_str(),
              a.out.c_str());
  std::printf("  clouds (open with pcl_viewer): %s/cloud/000000.pcd ...\n", a.out.c_str());
  std::printf("  pictures: %s/preview/000000.png ... (depth | rgb | instances | motion)\n",
              a.out.c_str());
  std::printf("  index of every file with SHA-256: %s/manifest.json\n", a.out.c_str());
  std::printf("  normals as colours (fast method): %s/normals/000000.png ...\n", a.out.c_str());
  std::printf(
      "  motion detected against ground truth: %s/motion_detected/000001.png ... (green: "
      "both, red: detected only, yellow: missed)\n",
      a.out.c_str());
  std::printf("  motion detection: precision %.3f, recall %.3f over %d frame pairs (%.1f s)\n",
              v.precision(), v.recall(), int(v.pairs.size()), sw.seconds());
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
