/// kinsim bench motion: milliseconds per frame of motion detection between consecutive frames
/// of the default sequence (noise on), at VGA and QVGA. The normals each frame needs for the
/// turn test are computed once per frame, outside the timed detection, and reported beside it.

#include <algorithm>
#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/parallel.hpp"
#include "common/stopwatch.hpp"
#include "core/motion/motion_detection.hpp"
#include "core/motion/motion_normals.hpp"
#include "harness/bench/bench.hpp"
#include "harness/frame_cloud.hpp"
#include "harness/motion_run_options.hpp"
#include "render/sequence/sequence_renderer.hpp"

namespace kinsim::harness {

namespace {

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct PreparedFrame {
  core::OrganizedCloud cloud;
  core::NormalCloud normals;
};

}  // namespace

nlohmann::json bench_motion(const BenchOptions& o) {
  const std::vector<std::string> sensors =
      o.sensor.empty() ? std::vector<std::string>{"kinect-vga", "kinect-qvga"}
                       : std::vector<std::string>{o.sensor};
  const MotionRunOptions defaults;
  nlohmann::json out;
  std::printf("%-12s %8s %12s %12s %12s %8s %9s\n", "sensor", "threads", "motion ms", "fastest ms",
              "normals ms", "pairs", "regions");
  for (const std::string& name : sensors) {
    SceneOverrides scene_opts = o.scene;
    scene_opts.sensor = name;
    const SceneSpec spec = scene_opts.load();
    SequenceRenderer renderer(spec, RenderOptions{o.threads});
    const int count = std::max(2, std::min(spec.frames, 30));
    std::vector<PreparedFrame> frames(static_cast<std::size_t>(count));
    std::vector<double> normal_ms;
    Frame f;
    for (int i = 0; i < count; ++i) {
      renderer.render(i, f);
      to_organized_cloud(f, frames[std::size_t(i)].cloud);
      Stopwatch sw;
      frames[std::size_t(i)].normals = core::estimate_motion_normals(
          frames[std::size_t(i)].cloud, defaults.normal_options(o.threads));
      normal_ms.push_back(sw.millis());
    }
    core::MotionOptions options = defaults.motion;
    options.threads = o.threads;
    core::MotionDetector detector(options);
    core::MotionResult r;
    std::vector<double> ms;
    std::size_t regions = 0;
    const int warmup = 3, timed = std::max(o.frames, 20);
    for (int k = 0; k < warmup + timed; ++k) {
      const std::size_t c = std::size_t(1 + k % (count - 1));
      Stopwatch sw;
      detector.detect(frames[c - 1].cloud, frames[c - 1].normals, frames[c].cloud,
                      frames[c].normals, r);
      if (k >= warmup) ms.push_back(sw.millis()), regions += r.regions.size();
    }
    const double motion = median_of(ms), normals = median_of(normal_ms);
    // The fastest pair: what a pair costs when no other process takes the cores.
    const double fastest = *std::min_element(ms.begin(), ms.end());
    std::printf("%-12s %8d %12.3f %12.3f %12.2f %8d %9.1f\n", name.c_str(),
                resolve_threads(o.threads), motion, fastest, normals, timed,
                double(regions) / timed);
    out[name] = {{"ms_per_frame", motion},
                 {"fastest_ms_per_frame", fastest},
                 {"normals_ms_per_frame", normals},
                 {"pairs_timed", timed},
                 {"threads", resolve_threads(o.threads)},
                 {"width", spec.sensor.width},
                 {"height", spec.sensor.height},
                 {"scene", spec.file},
                 {"options", defaults.json()}};
  }
  return out;
}

}  // namespace kinsim::harness
