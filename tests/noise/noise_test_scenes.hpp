#pragma once
/// Scenes and helpers shared by the noise tests: targets with closed-form geometry.

#include <cmath>
#include <cstring>
#include <string>

#include "render/sequence/sequence_renderer.hpp"

namespace kinsim::test {

/// Camera at the origin looking along world +x: optical z = world x, x = -y, y = -z.
inline const char* kCamera = "camera: {pose: {position: [0, 0, 0], look_at: [1, 0, 0]}}\n";

/// A plane facing the camera at depth z, turned by `angle_deg` about the vertical.
inline std::string plane(double z, double angle_deg = 0) {
  return "  - {name: plane, shape: {type: plane, size: [40, 40]}, pose: {position: [" +
         std::to_string(z) + ", 0, 0], rotation_deg: [0, 90, " + std::to_string(angle_deg) +
         "]}}\n";
}

/// A box face 0.6 m wide at 1.0 m in front of a wall at 1.5 m.
inline const char* kStepEdge =
    "  - {name: box, shape: {type: box, size: [0.2, 0.6, 0.6]}, pose: {position: [1.1, 0, 0]}}\n"
    "  - {name: wall, shape: {type: plane, size: [8, 8]}, pose: {position: [1.5, 0, 0], "
    "rotation_deg: [0, 90, 0]}}\n";

/// A cluttered scene within the range limits: slopes, curves, edges and shadows.
inline const char* kClutter =
    "  - {name: wall, shape: {type: plane, size: [9, 9]}, pose: {position: [2.5, 0, 0], "
    "rotation_deg: [0, 90, 10]}}\n"
    "  - {name: ball, shape: {type: sphere, radius: 0.3}, pose: {position: [1.6, 0.1, -0.05]}}\n"
    "  - {name: box, shape: {type: box, size: [0.3, 0.3, 0.3]}, pose: {position: [1.2, -0.4, 0.1], "
    "rotation_deg: [0, 0, 30]}}\n"
    "  - {name: ring, shape: {type: torus, major_radius: 0.25, minor_radius: 0.08}, pose: "
    "{position: [1.4, 0.5, 0.2], rotation_deg: [40, 0, 0]}}\n";

inline std::string scene(const std::string& objects, const std::string& sensor = "kinect-qvga",
                         const std::string& noise = "kinect") {
  return "sensor: " + sensor + "\nseed: 3\nnoise: " + noise + "\n" + kCamera + "objects:\n" +
         objects;
}

inline Frame render(const std::string& yaml, int index = 0, RenderOptions options = {}) {
  SequenceRenderer r(parse_scene(yaml, "test.yaml", "."), options);
  return r.render(index);
}

/// The same scene with a different noise configuration.
inline Frame render(const std::string& yaml, const NoiseConfig& noise, int index = 0,
                    RenderOptions options = {}) {
  SceneSpec spec = parse_scene(yaml, "test.yaml", ".");
  spec.noise = noise;
  SequenceRenderer r(spec, options);
  return r.render(index);
}

/// The per-pixel stages with white axial noise and no device distortion: each stage's
/// closed-form expectation holds alone.
inline NoiseConfig kinect() {
  return *NoiseConfig::preset("kinect-white");
}

/// The structured-light sensor, `noise: kinect`.
inline NoiseConfig structured_light() {
  return *NoiseConfig::preset("kinect");
}

inline bool same_bytes(const void* a, const void* b, std::size_t n) {
  return std::memcmp(a, b, n) == 0;
}

inline bool valid(float z) {
  return std::isfinite(z);
}

}  // namespace kinsim::test
