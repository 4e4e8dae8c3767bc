/// Frame hashes as golden cases: the first frames of every shipped scene (scenes/*.yaml that
/// are scenes, not dataset specs) written as `kinsim render` writes them (PCD, PNG, EXR; no
/// previews), each file's SHA-256, with noise off and on, at one resolution per case. The
/// renderer is deterministic, so each render runs with 1 and with 2 threads and the two must
/// give the same bytes before anything is compared. Besides the hashes, per frame the count of
/// pixels with a return and their mean depth: a failure then says how the frame changed.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dataset/dataset_spec.hpp"
#include "harness/golden/golden_case.hpp"
#include "render/scene/scene_spec.hpp"
#include "render/sequence/sequence_renderer.hpp"
#include "render/sequence/sequence_writer.hpp"

#ifndef KINSIM_SOURCE_DIR
#define KINSIM_SOURCE_DIR "."
#endif

namespace kinsim::harness {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Frames per scene and sequence: enough to cover motion and per-frame noise seeds.
constexpr int kFramesPerScene = 3;

/// scenes/*.yaml that load as scenes, by name; dataset specs are left out.
std::vector<fs::path> shipped_scenes() {
  const fs::path dir = fs::path(KINSIM_SOURCE_DIR) / "scenes";
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  std::vector<fs::path> scenes;
  for (const fs::path& p : out) {
    try {
      load_scene(p);
      scenes.push_back(p);
    } catch (const std::exception& scene_error) {
      try {
        load_dataset_spec(p);  // a dataset spec: not a scene to hash
      } catch (const std::exception&) {
        throw std::runtime_error(scene_error.what());
      }
    }
  }
  if (scenes.empty()) throw std::runtime_error(dir.string() + ": no scene files");
  return scenes;
}

/// One scene at one sensor and noise setting: the files' hashes and a summary per frame.
json render_frames(const fs::path& scene, const std::string& sensor, const std::string& noise,
                   int threads, const fs::path& dir) {
  SceneSpec spec = load_scene(scene);
  spec.sensor = *SensorModel::preset(sensor);
  spec.noise = *NoiseConfig::preset(noise);
  spec.frames = std::min(spec.frames, kFramesPerScene);
  SequenceRenderer renderer(spec, RenderOptions{threads});
  OutputOptions out;
  out.previews = false;
  out.threads = threads;
  SequenceWriter writer(dir, renderer.spec(), renderer.world(), out, "kinsim golden");
  json frames = json::array();
  for (int i = 0; i < spec.frames; ++i) {
    const Frame f = renderer.render(i);
    writer.write(f);
    std::size_t valid = 0;
    double sum = 0;
    for (const float d : f.depth)
      if (std::isfinite(d) && d > 0) ++valid, sum += d;
    json hashes = json::object();
    const std::string n = frame_name(i);
    for (const auto& [file, sha] : writer.files())
      if (file.find(n) != std::string::npos) hashes[file] = sha;
    frames.push_back({{"index", i},
                      {"valid_pixels", valid},
                      {"mean_depth_m", valid ? sum / double(valid) : 0.0},
                      {"sha256", hashes}});
  }
  return {{"scene", "scenes/" + scene.filename().string()},
          {"sensor", sensor},
          {"noise", noise},
          {"seed", spec.seed},
          {"frames", frames}};
}

json frame_hashes(const std::string& sensor, const GoldenRun& run) {
  json renders = json::array();
  int k = 0;
  for (const fs::path& scene : shipped_scenes())
    for (const char* noise : {"none", "kinect"}) {
      const fs::path base = run.scratch / std::to_string(k++);
      const json one = render_frames(scene, sensor, noise, 1, base / "t1");
      const json two = render_frames(scene, sensor, noise, 2, base / "t2");
      if (auto d = first_difference(one, two, exact_rule()))
        throw std::runtime_error(scene.string() + " (" + sensor + ", noise " + noise +
                                 "): 1 and 2 threads differ: " + d->what);
      renders.push_back(one);
    }
  return {{"frames_per_scene", kFramesPerScene},
          {"files",
           "cloud (PCD), depth (16-bit PNG, mm), depth_exr and gt_depth (EXR), rgb, "
           "labels/class, labels/instance, motion (PNG)"},
          {"renders", renders}};
}

GoldenCase frame_case(const std::string& sensor, const std::string& suffix, bool fast) {
  GoldenCase c;
  c.name = "frame_hashes_" + suffix;
  c.file = "frame_hashes_" + suffix + ".json";
  c.fast = fast;
  c.what = "SHA-256 of the files of the shipped scenes' first frames, " + sensor +
           ", noise none and kinect, identical with 1 and 2 threads";
  c.compute = [sensor](const GoldenRun& r) { return frame_hashes(sensor, r); };
  // Summary numbers first (to 1e-9: they come from the same bytes), then the hashes exactly.
  c.compare = [](const json& golden, const json& now) {
    return hashed_difference(golden, now, {0.0, 1e-9});
  };
  return c;
}

}  // namespace

std::vector<GoldenCase> frame_hash_cases() {
  return {frame_case("kinect-qvga", "qvga", true), frame_case("kinect-vga", "vga", false)};
}

}  // namespace kinsim::harness
