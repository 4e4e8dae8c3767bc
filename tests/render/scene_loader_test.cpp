#include <gtest/gtest.h>

#include <fstream>

#include "render/scene/default_scene.hpp"
#include "render/scene/scene_spec.hpp"
#include "tests/support/scene_text.hpp"

namespace kinsim {
namespace {

SceneSpec parse(const std::string& yaml) {
  return testing::parse_scene_text(yaml, "/scenes");
}

std::string error_of(const std::string& yaml) {
  return testing::scene_error_of(yaml, "/scenes");
}

TEST(SceneLoader, ParsesTheDocumentedSchema) {
  const SceneSpec s = parse(R"(
sensor: kinect-qvga
seed: 7
frames: 30
fps: 15
noise: none
camera:
  pose: {position: [0, 0, 1.0], look_at: [3, 0, 1.0], up: [0, 0, 1]}
objects:
  - name: floor
    class: floor
    shape: {type: plane, size: [8, 8]}
  - name: ball
    class: sphere
    shape: {type: sphere, radius: 0.15}
    trajectory:
      - {t: 0.0, position: [1.5, -0.5, 0.15]}
      - {t: 1.0, position: [1.5, 0.5, 0.15]}
  - name: part
    mesh: meshes/some.glb
    scale: 2.0
    color: [200, 50, 50]
    pose: {position: [2.2, 0.6, 0.0], rotation_deg: [0, 0, 45]}
)");
  EXPECT_EQ(s.sensor.width, 320);
  EXPECT_DOUBLE_EQ(s.sensor.fx, 290.0);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.frames, 30);
  EXPECT_DOUBLE_EQ(s.fps, 15.0);
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(s.objects[1].shape->type, ShapeSpec::Type::kSphere);
  EXPECT_DOUBLE_EQ(s.objects[1].shape->radius, 0.15);
  // Halfway along the trajectory the ball is at y = 0.
  const Eigen::Vector3d mid = s.objects[1].trajectory.at(0.5).translation();
  EXPECT_NEAR(mid.y(), 0.0, 1e-12);
  EXPECT_NEAR(mid.x(), 1.5, 1e-12);
  // Mesh paths resolve against the scene file's folder.
  EXPECT_EQ(*s.objects[2].mesh, std::filesystem::path("/scenes/meshes/some.glb"));
  EXPECT_EQ(s.objects[2].class_name, "object");
  EXPECT_EQ(s.objects[2].scale, Eigen::Vector3d::Constant(2.0));
  EXPECT_EQ((*s.objects[2].color)[0], 200);
  // Yaw 45 degrees turns local x towards +y.
  const Eigen::Vector3d x = s.objects[2].trajectory.at(0).rotation() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(x.y(), std::sqrt(0.5), 1e-12);
}

TEST(SceneLoader, RollPitchYawIsRzRyRx) {
  const SceneSpec s = parse(R"(
objects:
  - {name: a, shape: {type: box, size: [1, 1, 1]}, pose: {rotation_deg: [90, 90, 0]}}
)");
  // Rx(90) maps y to z; then Ry(90) maps z to x. So R * y = x.
  const Eigen::Vector3d y = s.objects[0].trajectory.at(0).rotation() * Eigen::Vector3d::UnitY();
  EXPECT_NEAR((y - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
}

TEST(SceneLoader, CameraLookAtGivesTheOpticalFrame) {
  const SceneSpec s = parse("camera: {pose: {position: [0, 0, 1], look_at: [3, 0, 1]}}\n");
  const Eigen::Isometry3d c = s.camera.trajectory.at(0);
  // Optical z forward along world +x, x right (world -y), y down (world -z).
  EXPECT_NEAR((c.rotation().col(2) - Eigen::Vector3d::UnitX()).norm(), 0, 1e-12);
  EXPECT_NEAR((c.rotation().col(0) + Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
  EXPECT_NEAR((c.rotation().col(1) + Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
  EXPECT_NEAR((c.translation() - Eigen::Vector3d(0, 0, 1)).norm(), 0, 1e-12);
}

TEST(SceneLoader, CameraRotationDegTurnsTheBodyFrame) {
  // Zero rotation: the body looks along world +x with z up, like look_at straight ahead.
  const SceneSpec s = parse("camera: {pose: {position: [0, 0, 1], rotation_deg: [0, 0, 0]}}\n");
  const Eigen::Isometry3d c = s.camera.trajectory.at(0);
  EXPECT_NEAR((c.rotation().col(2) - Eigen::Vector3d::UnitX()).norm(), 0, 1e-12);
  EXPECT_NEAR((c.rotation().col(1) + Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
}

TEST(SceneLoader, CustomSensorMapping) {
  const SceneSpec s = parse(
      "sensor: {width: 100, height: 50, fx: 80, fy: 81, baseline: 0.1, min_range: 0.2, "
      "max_range: 9}\n");
  EXPECT_EQ(s.sensor.width, 100);
  EXPECT_DOUBLE_EQ(s.sensor.cx, 49.5);
  EXPECT_DOUBLE_EQ(s.sensor.cy, 24.5);
  EXPECT_DOUBLE_EQ(s.sensor.fy, 81);
  EXPECT_DOUBLE_EQ(s.sensor.max_range, 9);
}

TEST(SceneLoader, EmptyObjectListIsValid) {
  EXPECT_TRUE(parse("objects: []\n").objects.empty());
  EXPECT_TRUE(parse("frames: 2\n").objects.empty());
}

TEST(SceneLoader, UnknownKeysAreRejectedWithFileLineAndKey) {
  EXPECT_EQ(error_of("seed: 1\ncolour: red\n").rfind("test.yaml:2: unknown key 'colour'", 0), 0u)
      << error_of("seed: 1\ncolour: red\n");
  const std::string nested = error_of(R"(objects:
  - name: a
    shape: {type: sphere, radius: 1}
    pose: {position: [0, 0, 0], rotaton_deg: [0, 0, 0]}
)");
  EXPECT_NE(nested.find("test.yaml:4:"), std::string::npos) << nested;
  EXPECT_NE(nested.find("'rotaton_deg'"), std::string::npos) << nested;
  EXPECT_NE(error_of("objects:\n  - {name: a, shape: {type: box, size: [1,1,1], radius: 2}}\n")
                .find("unknown key 'radius'"),
            std::string::npos);
}

TEST(SceneLoader, BadValuesNameTheirLine) {
  struct Case {
    const char* yaml;
    const char* expect;
  };
  const Case cases[] = {
      {"frames: 0\n", "test.yaml:1: frames must be >= 1"},
      {"frames: many\n", "test.yaml:1: frames must be an integer"},
      {"fps: -3\n", "test.yaml:1: fps must be > 0"},
      {"seed: -1\n", "test.yaml:1: seed must be >= 0"},
      {"sensor: kinect-v2\n", "test.yaml:1: unknown sensor 'kinect-v2'"},
      {"sensor: {width: 0}\n", "test.yaml:1: sensor.width must be in 1..16384"},
      {"sensor: {width: 16384, height: 16384}\n",
       "test.yaml:1: sensor: width x height must be at most 8294400 pixels (3840 x 2160)"},
      {"sensor: {fx: -5}\n", "test.yaml:1: sensor: focal lengths must be positive"},
      {"noise: heavy\n", "test.yaml:1: unknown noise model 'heavy'"},
      {"\nobjects:\n  - {name: b, shape: {type: sphere, radius: -0.1}}\n",
       "test.yaml:3: object 'b'.shape.radius must be > 0"},
      {"objects:\n  - {name: b, shape: {type: box, size: [1, 0, 1]}}\n",
       "test.yaml:2: object 'b'.shape.size must be > 0 in every axis"},
      {"objects:\n  - {name: b, shape: {type: box, size: [1, 1]}}\n",
       "test.yaml:2: object 'b'.shape.size must be a list of 3 numbers"},
      {"objects:\n  - {name: b, shape: {type: blob}}\n", "test.yaml:2: unknown shape type 'blob'"},
      {"objects:\n  - {name: b}\n", "test.yaml:2: object 'b' needs a shape or a mesh"},
      {"objects:\n  - {name: b, shape: {type: sphere, radius: 1}, scale: 0}\n",
       "test.yaml:2: object 'b'.scale must be in 1e-6..1e6"},
      {"objects:\n  - {name: b, shape: {type: sphere, radius: 1}, scale: 1e-300}\n",
       "test.yaml:2: object 'b'.scale must be in 1e-6..1e6"},
      {"camera:\n  pose: {position: [1e20, 0, 1], look_at: [0, 0, 0]}\n",
       "test.yaml:2: camera.pose.position must lie within 10000 m of the origin"},
      {"camera:\n  pose: {position: [0, 0, 1], look_at: [0, -1e5, 0]}\n",
       "test.yaml:2: camera.pose.look_at must lie within 10000 m of the origin"},
      {"seed: 1\nseed: 2\n", "test.yaml:2: key 'seed' given twice"},
      {"objects:\n  - {name: b, name: c, shape: {type: sphere, radius: 1}}\n",
       "test.yaml:2: key 'name' given twice"},
      {"seed: 1\n---\nseed: 2\n", "test.yaml:2: a second YAML document ('---'); a file holds one"},
      {"? [a, b]\n: 1\n", "test.yaml:1: a key must be a plain name"},
      {"objects:\n  - {name: b, shape: {type: sphere, radius: 1}, color: [0, 0, 300]}\n",
       "test.yaml:2: object 'b'.color must be three values in 0..255"},
      {"objects:\n  - {name: b, shape: {type: sphere, radius: 1}, pose: {position: [0, x, 0]}}\n",
       "test.yaml:2: object 'b'.pose.position must be a finite number, got 'x'"},
      {"objects:\n - {name: a, shape: {type: sphere, radius: 1}}\n - {name: a, shape: {type: "
       "sphere, radius: 1}}\n",
       "test.yaml:3: duplicate object name 'a'"},
      {"objects:\n  - name: b\n    shape: {type: sphere, radius: 1}\n    trajectory:\n      - {t: "
       "1, position: [0, 0, 0]}\n      - {t: 0.5, position: [1, 0, 0]}\n",
       "test.yaml:6: object 'b'.trajectory: keyframe times must increase"},
      {"camera: {pose: {position: [1, 1, 1], look_at: [1, 1, 1]}}\n",
       "test.yaml:1: camera.pose: look_at equals position"},
      {"objects: {a: 1}\n", "test.yaml:1: objects must be a list"},
      {"frames: [1\n", "test.yaml:2: malformed YAML"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_of(c.yaml);
    EXPECT_EQ(msg.rfind(c.expect, 0), 0u) << "yaml: " << c.yaml << "\nmessage: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;  // one line
  }
}

TEST(SceneLoader, MissingFileIsAnError) {
  try {
    load_scene("/nonexistent/scene.yaml");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.yaml: cannot open"),
              std::string::npos);
  }
}

TEST(SceneLoader, ShippedScenesParse) {
  for (const char* name : {"default.yaml", "tabletop.yaml", "room.yaml"}) {
    const auto path = std::filesystem::path(KINSIM_SOURCE_DIR) / "scenes" / name;
    EXPECT_NO_THROW(load_scene(path)) << path;
  }
}

TEST(SceneLoader, BuiltInDefaultSceneIsScenesDefaultYaml) {
  std::ifstream in(std::filesystem::path(KINSIM_SOURCE_DIR) / "scenes" / "default.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(default_scene_yaml(), text);
  const SceneSpec s = parse(default_scene_yaml());
  EXPECT_EQ(s.frames, 30);
  EXPECT_EQ(s.objects.size(), 5u);
}

}  // namespace
}  // namespace kinsim
