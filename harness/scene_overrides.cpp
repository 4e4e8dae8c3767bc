#include "harness/scene_overrides.hpp"

#include "harness/usage.hpp"
#include "render/scene/default_scene.hpp"
#include "render/scene/noise_loader.hpp"

#ifndef KINSIM_SOURCE_DIR
#define KINSIM_SOURCE_DIR "."
#endif

namespace kinsim::harness {

SceneSpec SceneOverrides::load() const {
  SceneSpec spec = scene.empty() ? parse_scene(default_scene_yaml(), default_scene_name(),
                                               std::filesystem::path(KINSIM_SOURCE_DIR) / "scenes")
                                 : load_scene(scene);
  if (!sensor.empty()) {
    auto preset = SensorModel::preset(sensor);
    if (!preset)
      throw UsageError("--sensor: unknown sensor '" + sensor +
                       "' (expected kinect-vga or kinect-qvga)");
    spec.sensor = *preset;
  }
  if (frames) {
    if (*frames < 1) throw UsageError("--frames must be >= 1, got " + std::to_string(*frames));
    spec.frames = *frames;
  }
  if (seed) {
    if (*seed < 0) throw UsageError("--seed must be >= 0");
    spec.seed = static_cast<std::uint64_t>(*seed);
  }
  if (!noise.empty()) {
    const auto preset = NoiseConfig::preset(noise);
    if (!preset)
      throw UsageError("--noise: unknown noise model '" + noise +
                       "' (expected none, kinect, kinect-fast or kinect-white)");
    spec.noise = *preset;
  }
  if (!noise_profile.empty()) {
    if (!noise.empty()) throw UsageError("--noise and --noise-profile exclude each other");
    spec.noise = load_noise_profile(noise_profile);
    spec.noise.profile = noise_profile;
  }
  return spec;
}

}  // namespace kinsim::harness
