#include "harness/bench/bench_core_input.hpp"

#include <filesystem>

#include "core/io/pcd_cloud.hpp"
#include "core/search/organized_search.hpp"
#include "harness/frame_cloud.hpp"
#include "harness/usage.hpp"
#include "render/sensor/noise_config.hpp"
#include "render/sequence/sequence_renderer.hpp"

namespace kinsim::harness {

namespace {

std::vector<std::string> requested_sensors(const std::string& sensor) {
  if (sensor.empty()) return {"kinect-vga", "kinect-qvga"};
  if (sensor != "kinect-vga" && sensor != "kinect-qvga")
    throw UsageError("--sensor: unknown sensor '" + sensor +
                     "' (expected kinect-vga or kinect-qvga)");
  return {sensor};
}

/// Frame 0 of the scene at the sensor's resolution, with the scene's noise model or, for a
/// noise-free scene, the Kinect preset.
CoreBenchInput rendered(const CoreBenchOptions& o, const std::string& sensor) {
  SceneOverrides scene = o.scene;
  scene.sensor = sensor;
  SceneSpec spec = scene.load();
  if (!spec.noise.enabled()) spec.noise = *NoiseConfig::preset("kinect");
  SequenceRenderer renderer(spec, RenderOptions{o.threads});
  const Frame frame = renderer.render(0);
  CoreBenchInput in;
  in.sensor = sensor;
  in.source = "frame 0 of " + spec.file + " (rendered, noise on)";
  to_organized_cloud(frame, in.cloud);
  return in;
}

}  // namespace

core::OrganizedCloud bin_half(const core::OrganizedCloud& cloud) {
  core::OrganizedCloud half;
  half.width = cloud.width / 2;
  half.height = cloud.height / 2;
  half.viewpoint = cloud.viewpoint;
  half.points.reserve(std::size_t(half.width) * half.height);
  for (int v = 0; v < half.height; ++v)
    for (int u = 0; u < half.width; ++u)
      half.points.push_back(cloud.points[std::size_t(2 * v) * cloud.width + 2 * u]);
  half.intrinsics = core::estimate_intrinsics(half).intrinsics;
  return half;
}

std::vector<CoreBenchInput> core_bench_inputs(const CoreBenchOptions& o) {
  const std::vector<std::string> sensors = requested_sensors(o.sensor);
  std::vector<CoreBenchInput> inputs;
  if (o.cloud.empty()) {
    for (const std::string& s : sensors) inputs.push_back(rendered(o, s));
    return inputs;
  }
  if (!std::filesystem::exists(o.cloud)) throw UsageError(o.cloud + ": no such file");
  core::OrganizedCloud full;
  try {
    full = core::to_organized_cloud(core::read_pcd(o.cloud));
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  for (const std::string& s : sensors) {
    CoreBenchInput in;
    in.sensor = s;
    in.source = o.cloud + (s == "kinect-vga" ? "" : " (binned 2x2)");
    in.cloud = s == "kinect-vga" ? full : bin_half(full);
    inputs.push_back(std::move(in));
  }
  return inputs;
}

}  // namespace kinsim::harness
