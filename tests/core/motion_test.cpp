/// Motion detection against frames whose motion is known by construction: a wall with a patch
/// in front of it that moves, turns, vanishes or casts a projector shadow.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/motion/connected_regions.hpp"
#include "core/motion/motion_detection.hpp"
#include "core/motion/motion_normals.hpp"

namespace {

using kinsim::core::MotionDetector;
using kinsim::core::MotionFlags;
using kinsim::core::MotionOptions;
using kinsim::core::MotionResult;
using kinsim::core::NormalCloud;
using kinsim::core::OrganizedCloud;

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr int W = 160, H = 120;

/// A wall at `wall` metres facing the camera (f = 145 px), with a square patch of `size`
/// pixels at `patch` metres whose top-left pixel is (u0, v0).
OrganizedCloud frame(int u0, int v0, int size, float patch = 1.5f, float wall = 2.5f) {
  OrganizedCloud c;
  c.width = W, c.height = H;
  c.intrinsics = {145.0, 145.0, (W - 1) / 2.0, (H - 1) / 2.0};
  c.points.resize(std::size_t(W) * H);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const bool on = u >= u0 && u < u0 + size && v >= v0 && v < v0 + size;
      const float z = on ? patch : wall;
      c.points[std::size_t(v) * W + u] = {float((u - c.intrinsics.cx) / c.intrinsics.fx) * z,
                                          float((v - c.intrinsics.cy) / c.intrinsics.fy) * z, z};
    }
  return c;
}

NormalCloud facing(const OrganizedCloud& c) {
  NormalCloud n;
  n.normals.assign(c.size(), Eigen::Vector3f(0, 0, -1));
  n.curvature.assign(c.size(), 0.0f);
  return n;
}

std::size_t count(const MotionResult& r, std::uint8_t flags) {
  std::size_t k = 0;
  for (std::uint8_t f : r.mask) k += f == flags;
  return k;
}

TEST(MotionDetection, IdenticalFramesHaveNoMotion) {
  const OrganizedCloud a = frame(40, 40, 30);
  const MotionResult r = MotionDetector().detect(a, facing(a), a, facing(a));
  EXPECT_EQ(r.moving_pixels, 0u);
  EXPECT_EQ(r.changed_pixels, 0u);
  EXPECT_TRUE(r.regions.empty());
  EXPECT_TRUE(r.moving_points.empty());
}

TEST(MotionDetection, NoiseWithinTheKinectModelIsNoMotion) {
  // Axial noise of Nguyen et al. at the wall's depth, independent per pixel and frame.
  const kinsim::core::DepthChangeThreshold model;
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, model.sigma_z(2.5f));
  OrganizedCloud a = frame(0, 0, 0), b = a;
  for (OrganizedCloud* c : {&a, &b})
    for (Eigen::Vector3f& p : c->points) p *= 1.0f + noise(rng) / p.z();
  const MotionResult r = MotionDetector().detect(a, {}, b, {});
  EXPECT_EQ(r.moving_pixels, 0u);
  // Single pixels beyond 3 sigma exist, and the clean-up removes them.
  EXPECT_LT(r.changed_pixels, a.size() / 100);
}

/// Pixel (u, v) of the square at (u0, v0) of `size` pixels, less what the detector explains
/// away: its outer ring, where the wall is seen a pixel away in the other frame (the lateral
/// noise tolerance), and the corners of what remains (3 moving neighbours, fewer than 4).
/// A moved patch's pixels less its ring, where the wall is seen a pixel away. (The neighbour
/// test takes the inner square's corners, which have 3 moving neighbours; the restored rim
/// gives them back.)
bool inner(int u, int v, int u0, int v0, int size) {
  const int a = u0 + 1, b = u0 + size - 2, c = v0 + 1, d = v0 + size - 2;
  return u >= a && u <= b && v >= c && v <= d;
}
constexpr std::size_t kInner30 = 28 * 28;

TEST(MotionDetection, MovedPatchGivesItsOldAndNewPixels) {
  const OrganizedCloud a = frame(30, 40, 30), b = frame(90, 40, 30);
  const MotionResult r = MotionDetector().detect(a, facing(a), b, facing(b));
  // New pixels came nearer, old pixels receded; nothing else.
  EXPECT_EQ(count(r, MotionFlags::kMovedHere), kInner30);
  EXPECT_EQ(count(r, MotionFlags::kMovedAway), kInner30);
  EXPECT_EQ(r.moving_pixels, 2 * kInner30);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const bool old_px = inner(u, v, 30, 40, 30);
      const bool new_px = inner(u, v, 90, 40, 30);
      const std::uint8_t expected = new_px   ? MotionFlags::kMovedHere
                                    : old_px ? MotionFlags::kMovedAway
                                             : 0;
      ASSERT_EQ(r.mask[std::size_t(v) * W + u], expected) << u << "," << v;
    }
  // Two regions in raster order of their first pixel: the old place first.
  ASSERT_EQ(r.regions.size(), 2u);
  const kinsim::core::MotionRegion& away = r.regions[0];
  EXPECT_EQ(away.u_min, 31);
  EXPECT_EQ(away.u_max, 58);
  EXPECT_EQ(away.v_min, 41);
  EXPECT_EQ(away.v_max, 68);
  EXPECT_EQ(away.pixels, int(kInner30));
  EXPECT_EQ(away.moved_away, int(kInner30));
  EXPECT_EQ(away.points, 0);
  EXPECT_TRUE(std::isnan(away.centroid.x()));
  const kinsim::core::MotionRegion& here = r.regions[1];
  EXPECT_EQ(here.u_min, 91);
  EXPECT_EQ(here.moved_here, int(kInner30));
  EXPECT_EQ(here.points, int(kInner30));
  // The patch's points, where they are now: its centre pixel (104.5, 54.5) at 1.5 m.
  EXPECT_NEAR(here.centroid.x(), (104.5 - 79.5) / 145.0 * 1.5, 1e-5);
  EXPECT_NEAR(here.centroid.y(), (54.5 - 59.5) / 145.0 * 1.5, 1e-5);
  EXPECT_NEAR(here.centroid.z(), 1.5, 1e-6);
  ASSERT_EQ(r.moving_points.size(), kInner30);
  EXPECT_EQ(r.moving_indices.front(), 41 * W + 91);
  EXPECT_EQ(r.moving_points.front(), b.points[41 * W + 91]);
}

TEST(MotionDetection, OverlapOfAFlatPatchNeedsTheNormalTest) {
  // The patch slides by 10 px; where it overlaps itself its depth is unchanged.
  const OrganizedCloud a = frame(30, 40, 30), b = frame(40, 40, 30);
  NormalCloud na = facing(a), nb = facing(b);
  // KTH's clean-up of 4 neighbours, so the counts below are the regions' whole shapes.
  MotionOptions four;
  four.min_neighbours = 4;
  MotionDetector detector(four);
  MotionResult r = detector.detect(a, na, b, nb);
  // A 10 x 30 strip less its corners: its ring, explained by the wall a pixel away, touches
  // pixels the 4-neighbour test kept and comes back as the strip's rim.
  constexpr std::size_t kStrip = 10 * 30 - 4;
  EXPECT_EQ(r.moving_pixels, 2 * kStrip);
  // Now the patch also turns by 30 deg: its overlap moves too.
  const Eigen::Vector3f turned(std::sin(0.5236f), 0.0f, -std::cos(0.5236f));
  for (int v = 40; v < 70; ++v)
    for (int u = 40; u < 70; ++u) nb.normals[std::size_t(v) * W + u] = turned;
  r = detector.detect(a, na, b, nb);
  // Every overlap pixel: no neighbour a pixel away shows the same depth with the same normal.
  EXPECT_EQ(count(r, MotionFlags::kMovedHere | MotionFlags::kMovedAway), 20u * 30u);
  // Untrusted normals (a curvature above the bound) do not count.
  for (int v = 40; v < 70; ++v)
    for (int u = 40; u < 70; ++u) nb.curvature[std::size_t(v) * W + u] = 0.5f;
  r = detector.detect(a, na, b, nb);
  EXPECT_EQ(r.moving_pixels, 2 * kStrip);
}

TEST(MotionDetection, ARegionThatOnlyTurnedIsNoise) {
  // A patch stays where it is and only its normals turn by 30 deg: no pixel changes depth,
  // as where a static surface's correlated noise tilts its normals.
  const OrganizedCloud a = frame(30, 40, 30);
  const NormalCloud na = facing(a);
  NormalCloud nb = facing(a);
  const Eigen::Vector3f turned(std::sin(0.5236f), 0.0f, -std::cos(0.5236f));
  for (int v = 40; v < 70; ++v)
    for (int u = 30; u < 60; ++u) nb.normals[std::size_t(v) * W + u] = turned;
  EXPECT_EQ(MotionDetector().detect(a, na, a, nb).moving_pixels, 0u);
  MotionOptions keep;
  keep.min_depth_share = 0;
  EXPECT_EQ(MotionDetector(keep).detect(a, na, a, nb).moving_pixels, 30u * 30u);
  // With a share of its pixels that changed depth (a moved neighbour strip), the region stays.
  OrganizedCloud b = a;
  for (int v = 40; v < 70; ++v)
    for (int u = 60; u < 70; ++u) b.points[std::size_t(v) * W + u] *= 0.8f;
  const MotionResult r = MotionDetector().detect(a, na, b, nb);
  EXPECT_GT(r.moving_pixels, 30u * 30u);
  EXPECT_EQ(r.regions.size(), 1u);
}

TEST(MotionDetection, VanishedAndAppearedPixelsMove) {
  const OrganizedCloud a = frame(0, 0, 0);
  OrganizedCloud b = a;
  for (int v = 50; v < 70; ++v)
    for (int u = 20; u < 40; ++u) b.points[std::size_t(v) * W + u].setConstant(kNan);
  MotionResult r = MotionDetector().detect(a, {}, b, {});
  // The 20 x 20 hole but its rim, where the wall is still seen a pixel away.
  EXPECT_EQ(count(r, MotionFlags::kMovedAway), 18u * 18u);
  EXPECT_EQ(r.moving_pixels, 18u * 18u);
  r = MotionDetector().detect(b, {}, a, {});
  EXPECT_EQ(count(r, MotionFlags::kMovedHere), 18u * 18u);
  MotionOptions off;
  off.appear_vanish = false;
  EXPECT_EQ(MotionDetector(off).detect(a, {}, b, {}).moving_pixels, 0u);
}

TEST(MotionDetection, ProjectorShadowIsNoMotion) {
  // A patch appears at 1.0 m before the wall at 2.5 m; the projector (7.5 cm to the right)
  // no longer lights the wall just left of it: f b (1/1.0 - 1/2.5) = 6.5 px.
  const OrganizedCloud a = frame(0, 0, 0);
  OrganizedCloud b = frame(80, 40, 30, 1.0f);
  for (int v = 40; v < 70; ++v)
    for (int u = 74; u < 80; ++u) b.points[std::size_t(v) * W + u].setConstant(kNan);
  MotionResult r = MotionDetector().detect(a, {}, b, {});
  // The patch only: its inner pixels and its left column, which no wall pixel borders now.
  EXPECT_EQ(r.moving_pixels, kInner30 + 28u);
  EXPECT_EQ(count(r, MotionFlags::kMovedHere), kInner30 + 28u);
  // The same hole without the patch beside it is motion.
  OrganizedCloud c = a;
  for (int v = 40; v < 70; ++v)
    for (int u = 74; u < 80; ++u) c.points[std::size_t(v) * W + u].setConstant(kNan);
  r = MotionDetector().detect(a, {}, c, {});
  EXPECT_GT(r.moving_pixels, 0u);
  MotionOptions no_shadow;
  no_shadow.baseline = 0;
  EXPECT_GT(MotionDetector(no_shadow).detect(a, {}, b, {}).moving_pixels, kInner30 + 28u);
}

TEST(MotionDetection, CleanUpDropsLonePixelsAndSmallRegions) {
  const OrganizedCloud a = frame(0, 0, 0);
  OrganizedCloud b = a;
  // A 7 x 7 blob comes nearer, its pixels alternately to 0.5 and 0.7 of the wall's depth, so
  // that no pixel inside is explained by a neighbour; the ring is (the wall a pixel away).
  for (int v = 60; v < 67; ++v)
    for (int u = 60; u < 67; ++u) b.points[std::size_t(v) * W + u] *= (u + v) % 2 ? 0.5f : 0.7f;
  // A lone pixel: explained by the wall beside it.
  b.points[10 * W + 10] *= 0.5f;
  MotionResult r = MotionDetector().detect(a, {}, b, {});
  EXPECT_EQ(r.changed_pixels, 25u);
  EXPECT_EQ(r.kept_pixels, 9u) << "the 3 x 3 core; the rim's pixels have 3 or 5 moving neighbours";
  EXPECT_EQ(r.moving_pixels, 0u) << "25 pixels with the rim restored, under min_region_pixels";
  MotionOptions small;
  small.min_region_pixels = 10;
  r = MotionDetector(small).detect(a, {}, b, {});
  EXPECT_EQ(r.moving_pixels, 25u);
  // Without the restored rim the neighbour test's core alone is left; the lone pixel never
  // comes back (it touches no kept pixel).
  small.restore_rim = false;
  EXPECT_EQ(MotionDetector(small).detect(a, {}, b, {}).moving_pixels, 0u) << "9 < 10 pixels";
  small.min_region_pixels = 5;
  EXPECT_EQ(MotionDetector(small).detect(a, {}, b, {}).moving_pixels, 9u);
  small.restore_rim = true;
  r = MotionDetector(small).detect(a, {}, b, {});
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_EQ(r.regions[0].u_min, 61);
  EXPECT_EQ(r.regions[0].v_max, 65);
  // With every changed pixel kept, the ring the wall explains touches kept pixels: the whole
  // 7 x 7 blob; without the rim restored, the 5 x 5 changed pixels.
  MotionOptions everything;
  everything.min_neighbours = 0;
  everything.min_region_pixels = 1;
  EXPECT_EQ(MotionDetector(everything).detect(a, {}, b, {}).moving_pixels, 49u);
  everything.restore_rim = false;
  EXPECT_EQ(MotionDetector(everything).detect(a, {}, b, {}).moving_pixels, 25u);
}

TEST(MotionDetection, SameResultForAnyThreadCount) {
  std::mt19937 rng(11);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  OrganizedCloud a = frame(20, 20, 40), b = frame(60, 30, 40);
  for (OrganizedCloud* c : {&a, &b})
    for (Eigen::Vector3f& p : c->points) p *= 1.0f + noise(rng);
  kinsim::core::NormalOptions fast;
  fast.normal_smoothing_size = 8;
  const NormalCloud na = kinsim::core::estimate_motion_normals(a, fast);
  const NormalCloud nb = kinsim::core::estimate_motion_normals(b, fast);
  MotionOptions one, two;
  one.threads = 1, two.threads = 2;
  const MotionResult r1 = MotionDetector(one).detect(a, na, b, nb);
  const MotionResult r2 = MotionDetector(two).detect(a, na, b, nb);
  EXPECT_GT(r1.moving_pixels, 0u);
  EXPECT_EQ(r1.mask, r2.mask);
  EXPECT_EQ(r1.moving_indices, r2.moving_indices);
  ASSERT_EQ(r1.regions.size(), r2.regions.size());
  for (std::size_t k = 0; k < r1.regions.size(); ++k)
    EXPECT_EQ(std::memcmp(&r1.regions[k].centroid, &r2.regions[k].centroid, sizeof(float) * 3), 0);
}

TEST(MotionDetection, RejectsMismatchedFrames) {
  const OrganizedCloud a = frame(0, 0, 0);
  OrganizedCloud small = a;
  small.width = W / 2, small.height = H / 2;
  small.points.resize(std::size_t(small.width) * small.height);
  EXPECT_THROW(MotionDetector().detect(a, {}, small, {}), std::invalid_argument);
  OrganizedCloud flat = a;
  flat.width = int(a.size()), flat.height = 1;
  EXPECT_THROW(MotionDetector().detect(flat, {}, flat, {}), std::invalid_argument);
  NormalCloud wrong;
  wrong.normals.resize(3);
  EXPECT_THROW(MotionDetector().detect(a, wrong, a, wrong), std::invalid_argument);
}

TEST(MotionNormals, BorderGetsNormalsAndPlanesStayExact) {
  // A tilted plane: every pixel, border included, has the plane's normal.
  OrganizedCloud c = frame(0, 0, 0);
  for (Eigen::Vector3f& p : c.points) p *= 1.0f / (1.0f + 0.3f * p.x() / p.z());
  kinsim::core::NormalOptions fast;
  const NormalCloud n = kinsim::core::estimate_motion_normals(c, fast);
  const Eigen::Vector3f expected = Eigen::Vector3f(0.3f, 0.0f, 1.0f).normalized() * -1.0f;
  for (std::size_t i = 0; i < c.size(); ++i) {
    ASSERT_TRUE(n.normals[i].allFinite()) << i;
    ASSERT_GT(n.normals[i].dot(expected), 0.9999f) << i;
  }
}

/// Brute-force labelling: repeated relaxation of the smallest label over 8-neighbours.
std::vector<int> brute_labels(const std::vector<std::uint8_t>& m, int w, int h) {
  std::vector<int> label(m.size(), -1);
  for (std::size_t i = 0; i < m.size(); ++i)
    if (m[i]) label[i] = int(i);
  for (bool changed = true; changed;) {
    changed = false;
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        int& l = label[std::size_t(v) * w + u];
        if (l < 0) continue;
        for (int dv = -1; dv <= 1; ++dv)
          for (int du = -1; du <= 1; ++du) {
            const int x = u + du, y = v + dv;
            if (x < 0 || y < 0 || x >= w || y >= h) continue;
            const int o = label[std::size_t(y) * w + x];
            if (o >= 0 && o < l) l = o, changed = true;
          }
      }
  }
  return label;
}

TEST(ConnectedRegions, MatchBruteForceOnRandomMasks) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 37, h = 23, min_pixels = 1 + trial % 6;
    std::vector<std::uint8_t> mask(std::size_t(w) * h);
    for (std::uint8_t& f : mask) f = std::uint8_t(rng() % 100 < 30 ? 1 + rng() % 3 : 0);
    const std::vector<int> label = brute_labels(mask, w, h);
    std::vector<int> size(mask.size(), 0);
    for (int l : label)
      if (l >= 0) ++size[std::size_t(l)];
    std::vector<std::uint8_t> got = mask;
    std::vector<int> pixels;
    const auto spans = kinsim::core::connected_regions(got, w, h, min_pixels, pixels);
    std::size_t kept_regions = 0, kept_pixels = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
      const bool keep = label[i] >= 0 && size[std::size_t(label[i])] >= min_pixels;
      ASSERT_EQ(got[i], keep ? mask[i] : 0) << trial << " " << i;
      kept_pixels += keep;
      kept_regions += keep && label[i] == int(i);
    }
    ASSERT_EQ(spans.size(), kept_regions);
    ASSERT_EQ(pixels.size(), kept_pixels);
    for (const auto& s : spans) {
      const int l = label[std::size_t(pixels[s.begin])];
      EXPECT_EQ(pixels[s.begin], l) << "a region starts at its first pixel in raster order";
      for (std::size_t q = s.begin; q < s.end; ++q) EXPECT_EQ(label[std::size_t(pixels[q])], l);
    }
  }
}

}  // namespace
