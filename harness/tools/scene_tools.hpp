#pragma once
/// `kinsim render`, `convert`, `mesh`, `dataset` and `demo`: scenes, meshes and datasets made
/// into files. Each run checks its options first and throws UsageError for bad input.

#include <string>

#include "harness/scene_overrides.hpp"

namespace kinsim::harness {

/// `kinsim render SCENE --out DIR`: the scene's frames in the kinsim, TUM or ROS bag layout.
struct RenderCommandOptions {
  SceneOverrides scene;
  std::string out;
  int threads = 0;
  std::string layout = "kinsim";
  std::string viewpoint = "sensor";
  std::string strategy = "instanced";
  bool no_preview = false;
};
void run_render(const RenderCommandOptions& options);

/// `kinsim convert MESH OUT`: a mesh's vertices (with texture colour) or N surface samples.
struct ConvertOptions {
  std::string in, out;
  long long sample = 0;
  long long seed = 0;
};
void run_convert(const ConvertOptions& options);

/// `kinsim mesh GENERATOR OUT`: one seeded instance of a generator, as .glb, .gltf, .obj or .ply.
struct MeshOptions {
  std::string generator, out;
  long long seed = 0;
};
void run_mesh(const MeshOptions& options);

/// `kinsim dataset SPEC --out DIR` (or --merge, --verify): a labeled dataset, in the kinsim
/// layout or (`format` "bop") the BOP one; an empty format is the kinsim layout.
struct DatasetOptions {
  std::string spec, out, verify, merge, format, browse;
  int shard = -1, num_shards = -1, threads = 0;
};
void run_dataset(const DatasetOptions& options);

/// `kinsim demo`: the default scene rendered and analysed (run_demo), then the online system on
/// the default sequence (run_online_demo).
struct DemoOptions {
  std::string out = "out/demo";
  int threads = 0;
};
void run_demo(const DemoOptions& options);
void run_online_demo(const DemoOptions& options);

}  // namespace kinsim::harness
