#pragma once
/// kinsim bench: suites that time kinsim against the reference implementations in one run.

#include <string>

#include <nlohmann/json.hpp>

#include "harness/scene_options.hpp"

namespace kinsim::cli {

struct BenchOptions {
  SceneOptions scene;
  std::string sensor;  ///< empty: both resolutions
  int threads = 0;
  int frames = 30;  ///< timed frames per configuration (median reported)
  std::string json;
};

/// {"kinect-vga": {"fps", "embree_fps", "ratio", ...}, "kinect-qvga": {...}}
nlohmann::json bench_render(const BenchOptions& options);

/// {"kinect-vga": {"ms_per_frame", "normals_ms_per_frame", ...}, "kinect-qvga": {...}}: median
/// motion detection time per frame pair of the default sequence; normals are not in the time.
nlohmann::json bench_motion(const BenchOptions& options);

}  // namespace kinsim::cli
