#pragma once
/// kinsim bench: suites that time kinsim against the reference implementations in one run.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/scene_overrides.hpp"

namespace kinsim::harness {

struct BenchOptions {
  SceneOverrides scene;
  std::string sensor;  ///< empty: both resolutions
  int threads = 0;
  int frames = 30;  ///< timed frames per configuration (median reported)
  /// bench pipeline: the demo's small classifier (trained in seconds) instead of the online
  /// system's; the stages' times barely change, classification's shrinks with the support vectors.
  bool quick_classifier = false;
  std::string json;
};

/// {"kinect-vga": {"fps", "embree_fps", "ratio", ...}, "kinect-qvga": {...}}
nlohmann::json bench_render(const BenchOptions& options);

/// kinsim bench core: the perception core against PCL 1.13 on the same organized cloud.
struct CoreBenchOptions {
  SceneOverrides scene;               ///< the rendered input (noise on), unless `cloud` is given
  std::string cloud;                  ///< a real organized frame (.pcd); QVGA bins it 2x2
  std::string sensor;                 ///< empty: both resolutions
  std::vector<float> radii;           ///< m; empty: each section's own radii
  std::vector<std::string> sections;  ///< empty: all
  int threads = 0;
  int repeat = 5;      ///< timed kinsim runs per measurement (median reported)
  int pcl_repeat = 1;  ///< timed PCL runs for the slow baselines (seconds each)
  int load = 0;        ///< busy threads kept running during the sections (busy_load.hpp)
  std::string json;
  std::string plots;  ///< directory for the SVG plots of time vs radius; empty: none
};

/// The names `--sections` accepts, in run order.
std::vector<std::string> core_bench_sections();

/// {"kinect-vga": {"input": {...}, "normals_exact": [...], ...}, "kinect-qvga": {...}}
nlohmann::json bench_core(const CoreBenchOptions& options);
/// {"kinect-vga": {"ms_per_frame", "normals_ms_per_frame", ...}, "kinect-qvga": {...}}: median
/// motion detection time per frame pair of the default sequence; normals are not in the time.
nlohmann::json bench_motion(const BenchOptions& options);
/// {"kinect-vga": {"render_ms", "noise_ms", "normals_ms", "motion_ms", "pfh_ms",
/// "classify_ms", "fps_perception", ...}, "kinect-qvga": {...}}: the online moving-shape
/// system's stages per frame, medians over the moving-ball sequence (--frames frames).
nlohmann::json bench_pipeline(const BenchOptions& options);

}  // namespace kinsim::harness
