/// The ground-truth motion mask: exactly the moving ball's pixels now and one frame ago.

#include <gtest/gtest.h>

#include <cmath>

#include "render/sequence/sequence_renderer.hpp"

namespace kinsim {
namespace {

const char* kScene = R"(
fps: 10
frames: 6
camera: {pose: {position: [0, 0, 0], look_at: [1, 0, 0]}}
objects:
  - {name: wall, shape: {type: plane, size: [9, 9]}, pose: {position: [3, 0, 0], rotation_deg: [0, 90, 0]}}
  - {name: post, shape: {type: box, size: [0.1, 0.1, 2]}, pose: {position: [1.0, 0.6, 0]}}
  - name: ball
    shape: {type: sphere, radius: 0.2}
    trajectory:
      - {t: 0.0, position: [2, -0.3, 0]}
      - {t: 1.0, position: [2, 0.3, 0]}
)";

/// +1 inside the ball's silhouette at time t, -1 outside, 0 too close to the edge to call.
int covers(const SensorModel& s, int u, int v, double t) {
  const Eigen::Vector3d c(-(-0.3 + 0.6 * t), 0, 2);  // optical x = -world y
  const Eigen::Vector3d d((u - s.cx) / s.fx, (v - s.cy) / s.fy, 1.0);
  // Squared distance of the centre from the ray, against r^2.
  const double along = c.dot(d) / d.dot(d);
  const double dist2 = (c - along * d).squaredNorm();
  if (std::abs(dist2 - 0.04) < 1e-4) return 0;
  return dist2 < 0.04 ? 1 : -1;
}

TEST(MotionMask, CoversTheBallsOldAndNewPixels) {
  SequenceRenderer r(parse_scene(kScene, "motion.yaml", "."));
  const SensorModel& s = r.spec().sensor;
  for (int index = 0; index < 6; ++index) {
    const Frame f = r.render(index);
    const double t = index / 10.0, t_prev = (index - 1) / 10.0;
    long expected_pixels = 0, mismatches = 0, edge = 0;
    for (int v = 0; v < s.height; ++v)
      for (int u = 0; u < s.width; ++u) {
        const std::size_t i = std::size_t(v) * s.width + u;
        int now = covers(s, u, v, t), before = index > 0 ? covers(s, u, v, t_prev) : -1;
        if (now == 0 || before == 0) {
          ++edge;
          continue;
        }
        // The static post hides the ball where it stands in front of it.
        const bool post = f.instance_id[i] == 2;
        const bool expected = !post && index > 0 && (now > 0 || before > 0);
        expected_pixels += expected;
        mismatches += expected != (f.motion[i] != 0);
        // Where the ball is now, the flag says so; where it only was, the other flag.
        if (expected && !post) {
          const bool here = now > 0, away = before > 0;
          mismatches += here != ((f.motion[i] & Frame::kMovedHere) != 0);
          mismatches += (away && !here) != (f.motion[i] == Frame::kMovedAway);
        }
      }
    EXPECT_EQ(mismatches, 0) << "frame " << index;
    if (index > 0) {
      EXPECT_GT(expected_pixels, 10000) << "frame " << index;
    }
    EXPECT_LT(edge, 2000);
    ASSERT_EQ(f.objects.size(), 3u);
    EXPECT_EQ(f.objects[2].moved, index > 0);
    EXPECT_FALSE(f.objects[0].moved);
  }
}

TEST(MotionMask, RenderingOutOfOrderGivesTheSameMask) {
  SequenceRenderer in_order(parse_scene(kScene, "motion.yaml", "."));
  SequenceRenderer jumping(parse_scene(kScene, "motion.yaml", "."));
  std::vector<Frame> a;
  for (int i = 0; i < 6; ++i) a.push_back(in_order.render(i));
  for (int i : {4, 1, 5, 0, 3, 2}) EXPECT_EQ(jumping.render(i).motion, a[i].motion) << i;
}

}  // namespace
}  // namespace kinsim
