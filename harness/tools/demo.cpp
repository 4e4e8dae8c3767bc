/// kinsim demo: the default scene rendered into a folder a person can browse.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "common/parallel.hpp"
#include "common/stopwatch.hpp"
#include "harness/experiments/online_run.hpp"
#include "harness/experiments/shapes/shape_classifiers.hpp"
#include "harness/experiments/shapes/shape_truth.hpp"
#include "harness/motion_run_options.hpp"
#include "harness/pictures/label_font.hpp"
#include "harness/pictures/motion_pictures.hpp"
#include "harness/scene_overrides.hpp"
#include "harness/tools/scene_tools.hpp"
#include "harness/usage.hpp"
#include "harness/validation/motion_validation.hpp"
#include "render/io/png_io.hpp"
#include "render/sequence/sequence_renderer.hpp"
#include "render/sequence/sequence_writer.hpp"

namespace kinsim::harness {

namespace {

std::string frame_name(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "%06d.png", index);
  return name;
}

}  // namespace

/// Renders the default sequence into the writer's layout and, on the same frames, runs normals
/// and motion detection, leaving a picture of each beside the rendered files.
void run_demo(const DemoOptions& a) {
  Stopwatch sw;
  SceneOverrides scene;  // the built-in default scene
  const SceneSpec spec = scene.load();
  SequenceRenderer renderer(spec, RenderOptions{a.threads});
  SequenceWriter writer(a.out, renderer.spec(), renderer.world(), OutputOptions{}, command_line());
  const std::filesystem::path out(a.out);
  const float near = float(spec.sensor.min_range), far = float(spec.sensor.max_range);
  const MotionRunOptions defaults;  // as `kinsim validate-motion` runs without options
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

/// The online moving-shape system on the default sequence: each frame's depth and colour with
/// the moving region boxed and named, into out/demo/online/.
void run_online_demo(const DemoOptions& a) {
  Stopwatch sw;
  const recognition::OnlinePipelineOptions options = default_online_options(a.threads);
  const recognition::SvmClassifier svm = train_online_classifier(options, a.threads, true);
  const double training_s = sw.seconds();
  SceneOverrides scene;  // the default sequence at QVGA, the online system's target resolution
  scene.sensor = "kinect-qvga";
  const SceneSpec spec = scene.load();
  const std::vector<std::string>& names = shape_class_names();
  const int sphere = int(std::find(names.begin(), names.end(), "sphere") - names.begin());
  const std::filesystem::path out = std::filesystem::path(a.out) / "online";
  std::filesystem::create_directories(out);
  const OnlineRun run = run_online_sequence(
      spec, sphere, svm, int(names.size()), options,
      [&](const Frame& f, const recognition::OnlinePipeline& pipeline) {
        Picture depth = depth_picture(f.depth, f.sensor);
        Picture colour{f.width(), f.height(), {}};
        colour.rgb.resize(f.size() * 3);
        for (std::size_t i = 0; i < f.size(); ++i)
          colour.rgb[3 * i] = f.rgb[i][0], colour.rgb[3 * i + 1] = f.rgb[i][1],
                         colour.rgb[3 * i + 2] = f.rgb[i][2];
        const recognition::OnlineDetection& d = pipeline.detection();
        const int scale = f.width() >= 640 ? 2 : 1;
        for (Picture* p : {&depth, &colour}) {
          if (d.found) {
            const core::MotionRegion& r = d.region;
            const Colour yellow{255, 230, 0};
            draw_box(*p, r.u_min, r.v_min, r.u_max, r.v_max, yellow, scale + 1);
            char label[64];
            std::snprintf(label, sizeof label, "%s %.0f%%", names[std::size_t(d.label)].c_str(),
                          100 * d.share);
            draw_text(*p, r.u_min, std::max(2 * scale, r.v_min - 10 * scale), label, yellow, scale);
          }
          char fps[64];
          std::snprintf(fps, sizeof fps, "%.0f FPS",
                        1000 / std::max(1e-3, pipeline.times().total()));
          draw_text(*p, 4 * scale, 4 * scale, fps, Colour{255, 255, 255}, scale);
        }
        const Picture both = side_by_side({depth, colour});
        write_png_rgb8(out / frame_name(f.index), both.width, both.height, both.rgb.data());
      });
  std::vector<double> perception;
  for (const OnlineFrameTimes& t : run.frames) perception.push_back(t.perception.total());
  const double ms = median_ms(perception);
  std::printf(
      "  online shape recognition (classifier trained in %.1f s): the moving ball named "
      "'sphere' in %d of %zu frames (found in %d); %.1f fps (%.2f ms median, normals + "
      "motion + 64 descriptors + SVM, %d threads, %dx%d)\n",
      training_s, run.correct, run.frames.size(), run.found, 1000 / ms, ms,
      resolve_threads(a.threads), spec.sensor.width, spec.sensor.height);
  std::printf("  pictures: %s/000001.png ... (depth | colour, the moving shape boxed and named)\n",
              out.string().c_str());
}

}  // namespace kinsim::harness
