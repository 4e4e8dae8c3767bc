/// glTF animations drive motion: a box whose node is keyframed slides across the image.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/sequence/sequence_renderer.hpp"

namespace kinsim {
namespace {

namespace fs = std::filesystem;

/// Writes a 0.4 m cube whose node translates along glTF -z (world +y) by 0.5 m in one second.
fs::path write_animated_box(const fs::path& dir) {
  fs::create_directories(dir);
  std::vector<float> positions;
  for (int i = 0; i < 8; ++i)
    for (int axis = 0; axis < 3; ++axis) positions.push_back((i >> axis & 1) ? 0.2f : -0.2f);
  const std::uint16_t faces[36] = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1,
                                   2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
  const float times[2] = {0.0f, 1.0f};
  const float translations[6] = {0, 0, 0, 0, 0, -0.5f};
  std::ofstream bin(dir / "box.bin", std::ios::binary);
  bin.write(reinterpret_cast<const char*>(positions.data()), 96);
  bin.write(reinterpret_cast<const char*>(faces), 72);
  bin.write(reinterpret_cast<const char*>(times), 8);
  bin.write(reinterpret_cast<const char*>(translations), 24);
  bin.close();
  std::ofstream(dir / "box.gltf") << R"({
  "asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "buffers": [{"uri": "box.bin", "byteLength": 200}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 96},
    {"buffer": 0, "byteOffset": 96, "byteLength": 72},
    {"buffer": 0, "byteOffset": 168, "byteLength": 8},
    {"buffer": 0, "byteOffset": 176, "byteLength": 24}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3",
     "min": [-0.2, -0.2, -0.2], "max": [0.2, 0.2, 0.2]},
    {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"},
    {"bufferView": 2, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
    {"bufferView": 3, "componentType": 5126, "count": 2, "type": "VEC3"}],
  "animations": [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
                  "samplers": [{"input": 2, "output": 3, "interpolation": "LINEAR"}]}]
})";
  return dir / "box.gltf";
}

TEST(AnimatedGltf, NodeAnimationMovesTheMeshAndTheMotionMask) {
  const fs::path dir = fs::temp_directory_path() / ("kinsim_anim_" + std::to_string(::getpid()));
  write_animated_box(dir);
  const std::string yaml = R"(
fps: 10
frames: 11
camera: {pose: {position: [0, 0, 0], look_at: [1, 0, 0]}}
objects:
  - {name: box, mesh: box.gltf, pose: {position: [2, 0, 0]}}
)";
  SequenceRenderer r(parse_scene(yaml, "anim.yaml", dir));
  ASSERT_TRUE(r.world().objects()[0].moves());
  const auto at = [](int u, int v) { return std::size_t(v) * 640 + u; };
  const Frame first = r.render(0);
  EXPECT_EQ(first.instance_id[at(320, 240)], 1);
  EXPECT_NEAR(first.depth[at(320, 240)], 1.8, 1e-4);  // front face at x = 2 - 0.2
  const Frame mid = r.render(5);
  std::size_t moving = 0;
  for (auto m : mid.motion) moving += m != 0;
  EXPECT_GT(moving, 100u);
  EXPECT_TRUE(mid.objects[0].moved);
  const Frame last = r.render(10);
  // World +y is image left: the box centre is now at u = 319.5 - 0.5 / 1.8 * 580 = 158.4.
  EXPECT_EQ(last.instance_id[at(158, 240)], 1);
  EXPECT_EQ(last.instance_id[at(320, 240)], 0);
  EXPECT_NEAR(last.depth[at(158, 240)], 1.8, 1e-4);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kinsim
