/// Noise profiles: what `kinsim noise fit` writes reads back to the same parameters, scenes
/// name them relative to themselves, and every bad key or value is one error naming the
/// profile's file and line.

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "../support/scratch_dir.hpp"
#include "render/noise/noise_config_json.hpp"
#include "render/scene/noise_loader.hpp"
#include "render/scene/scene_spec.hpp"

namespace kinsim {
namespace {

class NoiseProfile : public testing::ScratchDirTest {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  /// The message of the error loading `text` as a profile ("" when it loads).
  std::string error_of(const std::string& text) {
    try {
      load_noise_profile(write("bad.yaml", text));
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(NoiseProfile, WrittenProfilesReadBackToTheSameParameters) {
  NoiseConfig kinect = *NoiseConfig::preset("kinect");
  kinect.ir.shot_noise = 0.0731;
  kinect.matcher.min_score = 0.437;
  kinect.distortion.amplitude_px = 0.0623;
  kinect.pattern.device_seed = 12345;
  NoiseConfig fast = *NoiseConfig::preset("kinect-fast");
  fast.axial.base = 0.00173;
  fast.axial.correlation_px = 11;
  fast.distortion.scale_px = 77;
  for (const NoiseConfig& c : {kinect, fast}) {
    const auto file = write("profile.yaml", noise_profile_yaml(c, "fitted to\ntwo frames"));
    EXPECT_EQ(noise_config_json(load_noise_profile(file)), noise_config_json(c));
  }
}

TEST_F(NoiseProfile, ASceneNamesItsProfileRelativeToItself) {
  std::filesystem::create_directories(dir_ / "profiles");
  NoiseConfig c = *NoiseConfig::preset("kinect");
  c.ir.read_noise = 0.0071;
  write("profiles/device.yaml", noise_profile_yaml(c, "a device"));
  const auto scene = write("scene.yaml", "noise: {profile: profiles/device.yaml}\n");
  const SceneSpec spec = load_scene(scene);
  EXPECT_EQ(spec.noise.ir.read_noise, 0.0071);
  EXPECT_EQ(spec.noise.profile, (dir_ / "profiles/device.yaml").string());
  // Keys beside the profile override it.
  const auto tuned =
      write("tuned.yaml", "noise: {profile: profiles/device.yaml, ir: {ambient: 0.5}}\n");
  EXPECT_EQ(load_scene(tuned).noise.ir.ambient, 0.5);
  EXPECT_EQ(load_scene(tuned).noise.ir.read_noise, 0.0071);
}

TEST_F(NoiseProfile, EveryBadKeyOrValueIsAnErrorNamingFileAndLine) {
  const std::string file = (dir_ / "bad.yaml").string();
  const std::pair<const char*, const char*> cases[] = {
      {"model: kinect\nir: {ambient: 0.1, glow: 2}\n", ":2: unknown key 'glow' in noise.ir"},
      {"model: kinect\npattern: {dots: 3}\n", ":2: unknown key 'dots' in noise.pattern"},
      {"model: kinect\nmatcher: {window: 9}\n", ":2: unknown key 'window' in noise.matcher"},
      {"model: kinect\ndistortion: {size: 9}\n", ":2: unknown key 'size' in noise.distortion"},
      {"model: kinect\naxial: {correlation: 9}\n", ":2: unknown key 'correlation' in noise.axial"},
      {"model: kinect\nspeckle: {}\n", ":2: unknown key 'speckle' in noise"},
      {"model: kinect\nmatcher: {window_px: 8}\n", ":2: noise.matcher.window_px must be odd"},
      {"model: kinect\nmatcher: {window_px: 1}\n", ":2: noise.matcher.window_px must be odd"},
      {"model: kinect\nir: {read_noise: -1}\n", ":2: noise.ir.read_noise must be in"},
      {"model: kinect\nir: {shot_noise: .nan}\n", ":2: noise.ir.shot_noise must be a finite"},
      {"model: kinect\npattern: {dot_density: 0}\n", ":2: noise.pattern.dot_density must be in"},
      {"model: kinect\npattern: {device_seed: -3}\n", ":2: noise.pattern.device_seed must be >= 0"},
      {"model: kinect\nmatcher: {min_score: 2}\n", ":2: noise.matcher.min_score must be in"},
      {"model: kinect\ndistortion: {amplitude_px: 5}\n",
       ":2: noise.distortion.amplitude_px must be in"},
      {"model: kinect\nmatching_width: 8\n", ":2: noise.matching_width must be in 16..4096"},
      {"model: kinect-slow\n", ":1: unknown noise model 'kinect-slow'"},
      {"ir: {ambient: 0.1}\n", ":1: noise needs a model"},
      {"model: kinect\nprofile: other.yaml\n", "cannot name another profile"},
      {"- 1\n- 2\n", ":1: a noise profile must be a mapping"},
      {"model: kinect\nir: {ambient: [1\n", "malformed YAML"},
  };
  for (const auto& [text, expected] : cases) {
    SCOPED_TRACE(text);
    const std::string message = error_of(text);
    EXPECT_NE(message.find(file), std::string::npos) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST_F(NoiseProfile, AMissingProfileNamesItsPath) {
  const auto scene = write("scene.yaml", "noise: {profile: nowhere.yaml}\n");
  try {
    load_scene(scene);
    FAIL() << "loaded";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere.yaml: cannot open noise profile"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace kinsim
