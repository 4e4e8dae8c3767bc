/// The online experiment's scenes (harness/experiments/online_sequences.cpp, built in code) are
/// the scenes the scene file below describes, field for field: the room of scenes/default.yaml
/// with one shape moving across in front of the wall.

#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "harness/experiments/online_sequences.hpp"
#include "render/noise/noise_config_json.hpp"

namespace {

using kinsim::Keyframe;
using kinsim::ObjectSpec;
using kinsim::SceneSpec;
using kinsim::harness::OnlineSequence;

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
  const char* shape;
  const char* rotation;
};

const MovingShape kShapes[] = {
    {"{type: sphere, radius: 0.15}", ""},
    {"{type: cylinder, radius: 0.1, height: 0.45}", ""},
    {"{type: cone, radius: 0.15, height: 0.4}", ""},
    {"{type: torus, major_radius: 0.16, minor_radius: 0.06}", ", rotation_deg: [0, 90, 0]"},
};

SceneSpec parsed(const OnlineSequence& s, const MovingShape& m, const std::string& sensor) {
  char yaml[4096];
  std::snprintf(yaml, sizeof yaml, kRoom, s.name.c_str(), s.frames, s.name.c_str(),
                s.shape_class.c_str(), m.shape, s.z, m.rotation, s.z, m.rotation);
  SceneSpec spec = kinsim::parse_scene(yaml, "<online " + s.name + ">", ".");
  if (const auto p = kinsim::SensorModel::preset(sensor)) spec.sensor = *p;
  return spec;
}

/// Bit-equal keyframes.
void expect_same(const std::vector<Keyframe>& a, const std::vector<Keyframe>& b,
                 const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t, b[i].t) << what;
    EXPECT_EQ(a[i].position, b[i].position) << what;
    EXPECT_EQ(a[i].rotation.coeffs(), b[i].rotation.coeffs()) << what;
  }
}

void expect_same(const ObjectSpec& a, const ObjectSpec& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.class_name, b.class_name) << a.name;
  ASSERT_EQ(a.shape.has_value(), b.shape.has_value()) << a.name;
  EXPECT_EQ(a.shape->type, b.shape->type) << a.name;
  EXPECT_EQ(a.shape->size, b.shape->size) << a.name;
  EXPECT_EQ(a.shape->radius, b.shape->radius) << a.name;
  EXPECT_EQ(a.shape->height, b.shape->height) << a.name;
  EXPECT_EQ(a.shape->major_radius, b.shape->major_radius) << a.name;
  EXPECT_EQ(a.shape->minor_radius, b.shape->minor_radius) << a.name;
  EXPECT_EQ(a.mesh, b.mesh) << a.name;
  EXPECT_EQ(a.scale, b.scale) << a.name;
  ASSERT_EQ(a.color.has_value(), b.color.has_value()) << a.name;
  EXPECT_EQ(*a.color, *b.color) << a.name;
  EXPECT_EQ(a.ir_reflectance, b.ir_reflectance) << a.name;
  EXPECT_EQ(a.line, b.line) << a.name;
  expect_same(a.trajectory.keys(), b.trajectory.keys(), a.name);
}

TEST(OnlineScene, EqualsTheSceneFileItReplaces) {
  const std::vector<OnlineSequence> sequences = kinsim::harness::online_sequences(31);
  ASSERT_EQ(sequences.size(), std::size(kShapes));
  for (const std::string sensor : {"kinect-qvga", "kinect-vga"})
    for (std::size_t k = 0; k < sequences.size(); ++k) {
      const SceneSpec built = kinsim::harness::online_scene(sequences[k], sensor);
      const SceneSpec file = parsed(sequences[k], kShapes[k], sensor);
      SCOPED_TRACE(sequences[k].name + " " + sensor);
      EXPECT_EQ(built.file, file.file);
      EXPECT_EQ(built.base_dir, file.base_dir);
      EXPECT_EQ(built.sensor.name, file.sensor.name);
      EXPECT_EQ(built.sensor.width, file.sensor.width);
      EXPECT_EQ(built.sensor.fx, file.sensor.fx);
      EXPECT_EQ(built.seed, file.seed);
      EXPECT_EQ(built.frames, file.frames);
      EXPECT_EQ(built.fps, file.fps);
      EXPECT_EQ(kinsim::noise_config_json(built.noise).dump(),
                kinsim::noise_config_json(file.noise).dump());
      expect_same(built.camera.trajectory.keys(), file.camera.trajectory.keys(), "camera");
      ASSERT_EQ(built.objects.size(), file.objects.size());
      for (std::size_t i = 0; i < built.objects.size(); ++i)
        expect_same(built.objects[i], file.objects[i]);
    }
}

}  // namespace
