#include "harness/experiments/online_sequences.hpp"

#include <cstdio>

namespace kinsim::harness {

namespace {

/// The default scene without its ball; the moving shape is appended.
constexpr const char* kRoom = R"(description: %s moving in front of a wall; box and cylinder static
sensor: kinect-qvga
seed: 11
frames: %d
fps: 30
noise: kinect
camera:
  pose: {position: [0, 0, 1.0], look_at: [3, 0, 0.5], up: [0, 0, 1]}
objects:
  - name: floor
    class: floor
    shape: {type: plane, size: [8, 8]}
    color: [150, 140, 120]
  - name: wall
    class: wall
    shape: {type: plane, size: [3, 6]}
    pose: {position: [3, 0, 1.5], rotation_deg: [0, 90, 0]}
    color: [210, 210, 200]
  - name: box
    class: box
    shape: {type: box, size: [0.4, 0.4, 0.4]}
    pose: {position: [2.2, 0.6, 0.2], rotation_deg: [0, 0, 30]}
    color: [60, 120, 200]
  - name: static-cylinder
    class: static-cylinder
    shape: {type: cylinder, radius: 0.15, height: 0.6}
    pose: {position: [2.0, -0.7, 0.3]}
    color: [90, 170, 80]
  - name: %s
    class: %s
    shape: %s
    color: [220, 60, 50]
    trajectory:
      - {t: 0.0, position: [1.6, -0.5, %g]%s}
      - {t: 1.0, position: [1.6, 0.5, %g]%s}
)";

struct MovingShape {
  const char* name;
  const char* shape_class;
  const char* shape;
  double z;              ///< height of the shape's origin above the floor
  const char* rotation;  ///< keyframe rotation, or ""
};

constexpr MovingShape kShapes[] = {
    {"ball", "sphere", "{type: sphere, radius: 0.15}", 0.15, ""},
    {"cylinder", "cylinder", "{type: cylinder, radius: 0.1, height: 0.45}", 0.225, ""},
    {"cone", "cone", "{type: cone, radius: 0.15, height: 0.4}", 0.2, ""},
    {"torus", "torus", "{type: torus, major_radius: 0.16, minor_radius: 0.06}", 0.22,
     ", rotation_deg: [0, 90, 0]"},
};

}  // namespace

std::vector<OnlineSequence> online_sequences(int frames) {
  std::vector<OnlineSequence> out;
  for (const MovingShape& s : kShapes) {
    char yaml[4096];
    std::snprintf(yaml, sizeof yaml, kRoom, s.name, frames, s.name, s.shape_class, s.shape, s.z,
                  s.rotation, s.z, s.rotation);
    out.push_back({s.name, s.shape_class, yaml});
  }
  return out;
}

SceneSpec online_scene(const OnlineSequence& sequence, const std::string& sensor) {
  SceneSpec spec = parse_scene(sequence.yaml, "<online " + sequence.name + ">", ".");
  if (const auto s = SensorModel::preset(sensor)) spec.sensor = *s;
  return spec;
}

}  // namespace kinsim::harness
