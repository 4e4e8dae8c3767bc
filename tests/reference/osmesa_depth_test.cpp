// The Embree caster against an independent rasterizer: OpenGL (OSMesa) draws the same world
// from the same camera, and the two depth images must agree wherever both see a surface.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/sequence/sequence_renderer.hpp"
#include "tests/reference/osmesa_rasterizer.hpp"

namespace kinsim {
namespace {

/// Camera at the origin looking along world +x (optical z = world x, x = -y, y = -z).
const char* kCamera = "camera: {pose: {position: [0, 0, 0], look_at: [1, 0, 0]}}\n";

World world_of(const std::string& yaml) {
  return World::build(parse_scene(yaml, "test.yaml", "."));
}

/// A large plane whose centre lies `distance` ahead of the camera, turned `yaw_deg` about the
/// vertical from facing it.
std::string plane_scene(double distance, double yaw_deg) {
  std::ostringstream s;
  s << kCamera << "objects:\n  - {name: wall, shape: {type: plane, size: [12, 12]}, "
    << "pose: {position: [" << distance << ", 0, 0], rotation_deg: [0, 90, " << yaw_deg << "]}}\n";
  return s.str();
}

/// Depth at every pixel of the single plane of `world`, from the plane equation.
std::vector<double> plane_depth(const World& world, const SensorModel& s) {
  const WorldObject& wall = world.objects().at(0);
  const Eigen::Isometry3d camera_from_world = world.camera_at(0.0).inverse();
  const Eigen::Isometry3d camera_from_plane = camera_from_world * wall.pose_at(0.0);
  const Eigen::Vector3d n = camera_from_plane.linear().col(2);  // the plane primitive is z = 0
  const Eigen::Vector3d p0 = camera_from_plane.translation();
  std::vector<double> z(std::size_t(s.pixel_count()));
  for (int v = 0; v < s.height; ++v)
    for (int u = 0; u < s.width; ++u) {
      const Eigen::Vector3d d((u - s.cx) / s.fx, (v - s.cy) / s.fy, 1.0);
      z[std::size_t(v) * s.width + u] = p0.dot(n) / d.dot(n);  // d has z = 1: t is the depth
    }
  return z;
}

TEST(OsmesaRasterizer, FrontoParallelPlaneAtTwoMetres) {
  const World world = world_of(plane_scene(2.0, 0.0));
  const SensorModel s = SensorModel::kinect_vga();
  OsmesaRasterizer raster(s);
  const std::vector<float> depth = raster.render(world, 0.0, world.camera_at(0.0));
  ASSERT_EQ(depth.size(), std::size_t(s.pixel_count()));
  for (std::size_t i = 0; i < depth.size(); ++i) {
    ASSERT_TRUE(std::isfinite(depth[i])) << "pixel " << i;
    ASSERT_NEAR(depth[i], 2.0, 1e-4) << "pixel " << i;
  }
}

/// A plane turned left-right changes depth by millimetres per pixel, so a half-pixel or
/// mirrored-column error in the projection shows here (row order: the next test).
TEST(OsmesaRasterizer, TiltedPlaneMatchesTheFormulaAtPixelCentres) {
  const World world = world_of(plane_scene(2.0, 30.0));
  const SensorModel s = SensorModel::kinect_vga();
  OsmesaRasterizer raster(s);
  const std::vector<float> depth = raster.render(world, 0.0, world.camera_at(0.0));
  const std::vector<double> expected = plane_depth(world, s);
  double worst = 0.0;
  for (std::size_t i = 0; i < depth.size(); ++i) {
    ASSERT_TRUE(std::isfinite(depth[i])) << "pixel " << i;
    worst = std::max(worst, std::abs(depth[i] - expected[i]));
  }
  EXPECT_LT(worst, 1e-4);
  // A yaw tilts the plane left-right only: equal depth at the top and bottom of the middle
  // column, very different depth at the left and right ends of the top row.
  const double top = depth[std::size_t(s.width) / 2], bottom = depth[depth.size() - s.width / 2];
  EXPECT_NEAR(top, bottom, 1e-4);
  EXPECT_GT(std::abs(depth[0] - depth[std::size_t(s.width) - 1]), 0.5);
  std::cout << "[ raster   ] " << raster.description() << "; tilted plane worst error "
            << worst * 1e3 << " mm\n";
}

TEST(OsmesaRasterizer, TopRowIsTheTopOfTheImage) {
  // A plane pitched about the optical x axis: its depth changes from the top row to the
  // bottom one, so an image upside down fails.
  const std::string yaml = std::string(kCamera) +
                           "objects:\n  - {name: wall, shape: {type: plane, size: [12, 12]}, "
                           "pose: {position: [2, 0, 0], rotation_deg: [0, 70, 0]}}\n";
  const World world = world_of(yaml);
  const SensorModel s = SensorModel::kinect_vga();
  OsmesaRasterizer raster(s);
  const std::vector<float> depth = raster.render(world, 0.0, world.camera_at(0.0));
  const std::vector<double> expected = plane_depth(world, s);
  ASSERT_GT(std::abs(expected.front() - expected.back()), 0.3);  // the test can tell rows apart
  auto near_bound = [&](double z) {
    return std::abs(z - s.min_range) < 1e-3 || std::abs(z - s.max_range) < 1e-3;
  };
  for (std::size_t i = 0; i < depth.size(); ++i) {
    if (near_bound(expected[i])) continue;  // float rounding may fall either side
    if (!(expected[i] >= s.min_range && expected[i] <= s.max_range)) {
      EXPECT_FALSE(std::isfinite(depth[i])) << "pixel " << i;
      continue;
    }
    ASSERT_TRUE(std::isfinite(depth[i])) << "pixel " << i;
    ASSERT_NEAR(depth[i], expected[i], 1e-4) << "pixel " << i;
  }
}

TEST(OsmesaRasterizer, SurfacesOutsideTheSensorRangeHaveNoDepth) {
  const SensorModel s = SensorModel::kinect_vga();
  OsmesaRasterizer raster(s);
  for (double distance : {0.3, 5.0}) {
    const World world = world_of(plane_scene(distance, 0.0));
    const std::vector<float> depth = raster.render(world, 0.0, world.camera_at(0.0));
    for (float z : depth) ASSERT_FALSE(std::isfinite(z)) << "plane at " << distance << " m";
  }
}

struct Agreement {
  std::size_t both = 0;                       ///< pixels with depth in both images
  std::size_t either = 0;                     ///< pixels with depth in at least one
  std::size_t one_only = 0;                   ///< pixels with depth in exactly one
  std::size_t within = 0;                     ///< of `both`, those within the tolerance
  double median = 0.0, p99 = 0.0, max = 0.0;  ///< |difference| over `both`, m

  double agree_fraction() const { return both ? double(within) / both : 0.0; }
  double one_only_fraction() const { return either ? double(one_only) / either : 1.0; }
};

Agreement compare(const std::vector<float>& a, const std::vector<float>& b, double tolerance) {
  Agreement r;
  std::vector<double> diff;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool ha = std::isfinite(a[i]), hb = std::isfinite(b[i]);
    r.either += ha || hb;
    r.one_only += ha != hb;
    if (!(ha && hb)) continue;
    const double d = std::abs(double(a[i]) - double(b[i]));
    diff.push_back(d);
    r.within += d <= tolerance;
  }
  r.both = diff.size();
  if (diff.empty()) return r;
  auto quantile = [&](double q) {
    const auto k = std::size_t(q * double(diff.size() - 1));
    std::nth_element(diff.begin(), diff.begin() + std::ptrdiff_t(k), diff.end());
    return diff[k];
  };
  r.median = quantile(0.5);
  r.p99 = quantile(0.99);
  r.max = *std::max_element(diff.begin(), diff.end());
  return r;
}

/// Objects (by the caster's instance ids) owning pixels that differ by more than `tolerance`,
/// with how many: where to look when the agreement drops.
std::string disagreeing_objects(const World& world, const Frame& f, const std::vector<float>& ref,
                                double tolerance) {
  std::vector<std::size_t> bad(world.objects().size() + 1, 0), hit(bad.size(), 0);
  for (std::size_t i = 0; i < ref.size(); ++i) {
    if (!std::isfinite(ref[i]) || !std::isfinite(f.gt_depth[i])) continue;
    ++hit[f.instance_id[i]];
    bad[f.instance_id[i]] += std::abs(double(ref[i]) - double(f.gt_depth[i])) > tolerance;
  }
  std::ostringstream s;
  for (std::size_t id = 1; id < bad.size(); ++id)
    if (bad[id]) s << " " << world.objects()[id - 1].name << " " << bad[id] << "/" << hit[id];
  return s.str().empty() ? " none" : s.str();
}

class ShippedScene : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScene, EmbreeDepthAgreesWithRasterizedDepth) {
  constexpr double kTolerance = 1e-3;  // m
  const std::string name = GetParam();
  const SceneSpec spec = load_scene(std::filesystem::path(KINSIM_SOURCE_DIR) / "scenes" / name);
  OsmesaRasterizer raster(spec.sensor);

  // First, middle and last frame: objects and camera move between them.
  std::vector<int> frames{0, spec.frames / 2, spec.frames - 1};
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  for (CastStrategy strategy : {CastStrategy::kInstanced, CastStrategy::kFlattened}) {
    SequenceRenderer renderer(spec, {0, strategy});
    for (int index : frames) {
      // gt_depth is the caster's own depth, before any sensor noise the scene asks for.
      const Frame f = renderer.render(index);
      const std::vector<float> ref =
          raster.render(renderer.world(), spec.frame_time(index), f.world_from_camera);
      ASSERT_EQ(ref.size(), f.gt_depth.size());
      const Agreement a = compare(f.gt_depth, ref, kTolerance);

      std::ostringstream line;
      line << std::fixed << std::setprecision(4) << name << " frame " << index << " ("
           << cast_strategy_name(strategy) << "): " << a.both << " px hit by both, "
           << 100.0 * a.agree_fraction() << "% within 1 mm, |diff| median " << a.median * 1e3
           << " mm, p99 " << a.p99 * 1e3 << " mm, max " << a.max * 1e3 << " mm; hit by one only "
           << a.one_only << " px (" << 100.0 * a.one_only_fraction() << "% of " << a.either << ")";
      std::cout << "[ compare  ] " << line.str() << "\n"
                << "[ compare  ]   > 1 mm by object:"
                << disagreeing_objects(renderer.world(), f, ref, kTolerance) << "\n";
      const std::string key =
          std::string(cast_strategy_name(strategy)) + "_frame" + std::to_string(index);
      RecordProperty(key + "_agree_fraction", std::to_string(a.agree_fraction()));
      RecordProperty(key + "_median_mm", std::to_string(a.median * 1e3));
      RecordProperty(key + "_p99_mm", std::to_string(a.p99 * 1e3));
      RecordProperty(key + "_one_only_fraction", std::to_string(a.one_only_fraction()));

      EXPECT_GT(a.both, f.size() / 2) << line.str();
      EXPECT_GE(a.agree_fraction(), 0.995) << line.str();
      EXPECT_LT(a.one_only_fraction(), 0.01) << line.str();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScene,
                         ::testing::Values("default.yaml", "tabletop.yaml", "room.yaml"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string n = info.param;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace kinsim
