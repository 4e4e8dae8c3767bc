/// `noise:` in scene files: presets, per-stage overrides, and errors naming file and line.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "render/noise/noise_config_json.hpp"
#include "render/scene/scene_spec.hpp"
#include "tests/support/scene_text.hpp"

namespace kinsim {
namespace {

SceneSpec parse(const std::string& yaml) {
  return testing::parse_scene_text(yaml, ".");
}

std::string error_of(const std::string& yaml) {
  return testing::scene_error_of(yaml, ".");
}

TEST(NoiseScene, PresetsByName) {
  EXPECT_FALSE(parse("noise: none\n").noise.enabled());
  const NoiseConfig k = parse("noise: kinect\n").noise;
  EXPECT_TRUE(k.enabled());
  EXPECT_TRUE(k.lateral.enabled && k.shadow.enabled && k.axial.enabled && k.quantization.enabled &&
              k.dropout.enabled);
  EXPECT_DOUBLE_EQ(k.lateral.sigma_px, 0.5);
  EXPECT_DOUBLE_EQ(k.axial.base, 0.0012);
  EXPECT_DOUBLE_EQ(k.quantization.steps_per_px, 8);
  EXPECT_DOUBLE_EQ(k.dropout.grazing_deg, 80);
  EXPECT_EQ(k.dropout.window_px, 9);
  EXPECT_TRUE(NoiseConfig::preset("kinect").has_value());
  EXPECT_FALSE(NoiseConfig::preset("heavy").has_value());
}

TEST(NoiseScene, MappingOverridesEachStage) {
  const NoiseConfig c = parse(R"(noise:
  model: kinect-fast
  matching_width: 320
  shadow: {enabled: false}
  lateral: {sigma_px: 0.8, method: recast}
  axial: {base: 0.002, quadratic: 0.003, z_offset: 0.5, angular: 0}
  quantization: {steps_per_px: 4, depth_unit: 0}
  dropout: {grazing_deg: 70, grazing_ramp_deg: 2, window_px: 7, min_consistent: 0.5, jump_px: 1, range: false}
)")
                            .noise;
  EXPECT_EQ(c.model, NoiseConfig::Model::kKinectFast);
  EXPECT_EQ(c.matching_width, 320);
  EXPECT_FALSE(c.shadow.enabled);
  EXPECT_DOUBLE_EQ(c.lateral.sigma_px, 0.8);
  EXPECT_EQ(c.lateral.method, LateralJitterConfig::Method::kRecast);
  EXPECT_DOUBLE_EQ(c.axial.quadratic, 0.003);
  EXPECT_DOUBLE_EQ(c.quantization.depth_unit, 0);
  EXPECT_EQ(c.dropout.window_px, 7);
  EXPECT_FALSE(c.dropout.range);
  // The manifest's record of it.
  const nlohmann::json j = noise_config_json(c);
  EXPECT_EQ(j["model"], "kinect-fast");
  EXPECT_EQ(j["lateral"]["method"], "recast");
  EXPECT_EQ(j["dropout"]["window_px"], 7);
  EXPECT_EQ(noise_config_json(NoiseConfig{}).dump(), R"({"model":"none"})");
}

TEST(NoiseScene, UnknownKeysAndBadValuesNameTheirLine) {
  struct Case {
    const char* yaml;
    const char* expect;
  };
  const Case cases[] = {
      {"noise: heavy\n", "test.yaml:1: unknown noise model 'heavy'"},
      {"noise:\n  model: kinect\n  lateral: {sigma: 1}\n",
       "test.yaml:3: unknown key 'sigma' in noise.lateral"},
      {"noise:\n  model: kinect\n  blur: 2\n", "test.yaml:3: unknown key 'blur' in noise"},
      {"noise:\n  model: kinect\n  dropout:\n    grazing: 80\n",
       "test.yaml:4: unknown key 'grazing' in noise.dropout"},
      {"noise: {shadow: {enabled: false}}\n", "test.yaml:1: noise needs a model"},
      {"noise:\n  model: kinect\n  shadow: {enabled: maybe}\n",
       "test.yaml:3: noise.shadow.enabled must be true or false"},
      {"noise:\n  model: kinect\n  lateral: {sigma_px: -1}\n",
       "test.yaml:3: noise.lateral.sigma_px must be in"},
      {"noise:\n  model: kinect\n  lateral: {method: bilinear}\n",
       "test.yaml:3: unknown noise.lateral.method 'bilinear'"},
      {"noise:\n  model: kinect\n  dropout: {window_px: 8}\n",
       "test.yaml:3: noise.dropout.window_px must be odd"},
      {"noise:\n  model: kinect\n  dropout: {grazing_deg: 95}\n",
       "test.yaml:3: noise.dropout.grazing_deg must be in"},
      {"noise:\n  model: kinect\n  quantization: {steps_per_px: 0}\n",
       "test.yaml:3: noise.quantization.steps_per_px must be in [1, 256]"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_of(c.yaml);
    EXPECT_EQ(msg.rfind(c.expect, 0), 0u) << "yaml: " << c.yaml << "\nmessage: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace kinsim
