#include "recognition/segmentation/background_subtraction.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "harness/frame_cloud.hpp"
#include "render/scene/default_scene.hpp"
#include "render/scene/scene_spec.hpp"
#include "render/scene/world.hpp"
#include "render/sequence/sequence_renderer.hpp"

namespace kinsim::recognition {
namespace {

/// The default scene (Kinect noise on) at frame `index`, with or without its rolling ball. The
/// two renders share the seed, so the empty scene's noise is that of another capture of the
/// same room, as a background model would be.
Frame render_default(int index, bool with_ball) {
  SceneSpec spec = parse_scene(default_scene_yaml(), "<default>", ".");
  // The per-pixel model the thresholds are tuned on (docs/noise-model.md).
  spec.noise = *NoiseConfig::preset("kinect-white");
  if (!with_ball)
    spec.objects.erase(std::remove_if(spec.objects.begin(), spec.objects.end(),
                                      [](const ObjectSpec& o) { return o.name == "ball"; }),
                       spec.objects.end());
  SequenceRenderer renderer(spec, {1, CastStrategy::kInstanced});
  return renderer.render(index);
}

int ball_id() {
  SequenceRenderer renderer(parse_scene(default_scene_yaml(), "<default>", "."));
  for (const WorldObject& o : renderer.world().objects())
    if (o.name == "ball") return o.instance_id;
  return -1;
}

TEST(BackgroundSubtraction, FindsTheDefaultScenesBall) {
  const Frame background = render_default(0, false);
  const int ball = ball_id();
  for (const int index : {0, 15}) {
    const Frame frame = render_default(index, true);
    const std::vector<std::uint8_t> mask =
        foreground_mask(harness::organized_cloud(background), harness::organized_cloud(frame), {});
    std::size_t hits = 0, flagged = 0, truth = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
      const bool is_ball = frame.instance_id[i] == ball && frame.points[i].allFinite();
      truth += is_ball;
      flagged += mask[i] != 0;
      hits += is_ball && mask[i] != 0;
      if (mask[i]) {
        EXPECT_TRUE(frame.points[i].allFinite());
      }
    }
    ASSERT_GT(truth, 1000u);
    // The ball's rim against the floor it stands on differs by less than the noise allows.
    EXPECT_GT(double(hits) / double(truth), 0.9) << "frame " << index;
    EXPECT_GT(double(hits) / double(flagged), 0.98) << "frame " << index;
  }
}

TEST(BackgroundSubtraction, EmptySceneAgainstItselfIsBackground) {
  // Two captures of the empty room (frames 0 and 20: different noise, nothing moved).
  const Frame a = render_default(0, false), b = render_default(20, false);
  const std::vector<std::uint8_t> mask =
      foreground_mask(harness::organized_cloud(a), harness::organized_cloud(b), {});
  EXPECT_EQ(std::count(mask.begin(), mask.end(), 1), 0);
}

TEST(BackgroundSubtraction, SameMaskForAnyThreadCount) {
  const core::OrganizedCloud bg = harness::organized_cloud(render_default(0, false));
  const core::OrganizedCloud f = harness::organized_cloud(render_default(5, true));
  BackgroundOptions one, two;
  one.threads = 1, two.threads = 2;
  EXPECT_EQ(foreground_mask(bg, f, one), foreground_mask(bg, f, two));
}

TEST(BackgroundSubtraction, MaskedKeepsOnlyTheMask) {
  core::OrganizedCloud c;
  c.width = 2, c.height = 2;
  c.points = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  const core::OrganizedCloud m = masked(c, {1, 0, 0, 1});
  EXPECT_EQ(m.width, 2);
  EXPECT_EQ(m.valid_count(), 2u);
  EXPECT_TRUE(m.valid(0) && m.valid(3));
  EXPECT_THROW(masked(c, {1, 0}), std::invalid_argument);
  core::OrganizedCloud small = c;
  small.width = 1, small.height = 4;
  EXPECT_THROW(foreground_mask(c, small, {}), std::invalid_argument);
}

}  // namespace
}  // namespace kinsim::recognition
