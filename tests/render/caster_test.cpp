/// The caster against analytic geometry: planes and spheres have closed-form depth.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "render/sequence/sequence_renderer.hpp"

namespace kinsim {
namespace {

/// Camera at the origin looking along world +x (optical z = world x, x = -y, y = -z).
const char* kCamera = "camera: {pose: {position: [0, 0, 0], look_at: [1, 0, 0]}}\n";

Frame render_scene(const std::string& yaml, int index = 0, RenderOptions options = {}) {
  SequenceRenderer r(parse_scene(yaml, "test.yaml", "."), options);
  return r.render(index);
}

/// Ray parameter of the first intersection of o + t d with the sphere, or NaN.
double ray_sphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c,
                  double r, double* margin = nullptr) {
  const Eigen::Vector3d oc = o - c;
  const double a = d.dot(d), b = 2 * oc.dot(d), cc = oc.dot(oc) - r * r;
  const double disc = b * b - 4 * a * cc;
  if (margin) *margin = disc / (4 * a);
  if (disc < 0) return NAN;
  const double t = (-b - std::sqrt(disc)) / (2 * a);
  return t > 0 ? t : NAN;
}

TEST(Caster, PlaneDepthMatchesTheFormula) {
  // A plane 1.5 m ahead, tilted 30 degrees about the vertical axis.
  const std::string yaml = std::string(kCamera) + R"(
objects:
  - name: wall
    shape: {type: plane, size: [10, 10]}
    pose: {position: [1.5, 0, 0], rotation_deg: [0, 90, 30]}
)";
  const Frame f = render_scene(yaml);
  const SensorModel& s = f.sensor;
  // Plane normal in the optical frame: world normal Rz(30) * x, world (x, y, z) -> optical
  // (-y, -z, x). The plane passes through optical (0, 0, 1.5).
  const double c30 = std::cos(M_PI / 6), s30 = std::sin(M_PI / 6);
  const Eigen::Vector3d n(-s30, 0, c30);
  const Eigen::Vector3d p0(0, 0, 1.5);
  int checked = 0;
  for (int v = 0; v < s.height; ++v)
    for (int u = 0; u < s.width; ++u) {
      const std::size_t i = std::size_t(v) * s.width + u;
      const Eigen::Vector3d d((u - s.cx) / s.fx, (v - s.cy) / s.fy, 1.0);
      const double z = p0.dot(n) / d.dot(n);  // d has z = 1, so t is the depth
      ASSERT_TRUE(std::isfinite(f.depth[i])) << u << "," << v;
      EXPECT_NEAR(f.depth[i], z, 1e-4) << u << "," << v;
      EXPECT_NEAR(f.points[i].x(), d.x() * z, 1e-4);
      EXPECT_NEAR(f.points[i].y(), d.y() * z, 1e-4);
      // Two-sided surfaces: the normal faces the camera.
      EXPECT_NEAR(std::abs(f.normals[i].cast<double>().dot(n)), 1.0, 1e-5);
      EXPECT_LT(f.normals[i].cast<double>().dot(d), 0.0);
      ++checked;
    }
  EXPECT_EQ(checked, 640 * 480);
  EXPECT_EQ(f.gt_depth, f.depth);
}

TEST(Caster, FrontoParallelPlaneAtOneAndAHalfMetres) {
  const Frame f = render_scene(std::string(kCamera) +
                               "objects:\n  - {name: w, shape: {type: plane, size: [9, 9]}, "
                               "pose: {position: [1.5, 0, 0], rotation_deg: [0, 90, 0]}}\n");
  for (float z : f.depth) ASSERT_NEAR(z, 1.5, 1e-4);
}

TEST(Caster, SphereDepthAndNormalsMatchTheFormula) {
  for (CastStrategy strategy : {CastStrategy::kInstanced, CastStrategy::kFlattened}) {
    const std::string yaml = std::string(kCamera) +
                             "objects:\n  - {name: ball, shape: {type: sphere, radius: 0.3}, "
                             "pose: {position: [2.0, 0.1, -0.05]}}\n";
    const Frame f = render_scene(yaml, 0, {0, strategy});
    const SensorModel& s = f.sensor;
    const Eigen::Vector3d c(-0.1, 0.05, 2.0);  // the centre in the optical frame
    int hits = 0, silhouette = 0;
    for (int v = 0; v < s.height; ++v)
      for (int u = 0; u < s.width; ++u) {
        const std::size_t i = std::size_t(v) * s.width + u;
        const Eigen::Vector3d d((u - s.cx) / s.fx, (v - s.cy) / s.fy, 1.0);
        double margin;
        const double t = ray_sphere(Eigen::Vector3d::Zero(), d, c, 0.3, &margin);
        if (std::abs(margin) < 1e-5) {  // grazing: float and double may disagree
          ++silhouette;
          continue;
        }
        ASSERT_EQ(std::isfinite(t), std::isfinite(f.depth[i])) << u << "," << v;
        if (!std::isfinite(t)) continue;
        ++hits;
        EXPECT_NEAR(f.depth[i], t, 1e-4) << u << "," << v;
        const Eigen::Vector3d n = (d * t - c).normalized();
        EXPECT_GT(f.normals[i].cast<double>().dot(n), 1 - 1e-4) << u << "," << v;
        EXPECT_EQ(f.instance_id[i], 1);
        EXPECT_EQ(f.class_id[i], 1);
      }
    // The ball covers about pi (0.3 * 580 / 2)^2 pixels.
    EXPECT_NEAR(hits, M_PI * std::pow(0.3 * 580 / 2.0, 2), 0.05 * hits);
    EXPECT_LT(silhouette, 50);
  }
}

TEST(Caster, TessellatedShapesStayWithinTheirChordTolerance) {
  // A vertical cylinder seen side-on: depth along the centre row is r - sqrt(r^2 - x^2) in
  // front of the axis; the tessellation may only cut inside by its chord tolerance.
  const std::string yaml = std::string(kCamera) +
                           "objects:\n  - {name: c, shape: {type: cylinder, radius: 0.2, "
                           "height: 1}, pose: {position: [1.5, 0, 0]}}\n";
  const Frame f = render_scene(yaml);
  const SensorModel& s = f.sensor;
  const int v = 240;
  for (int u = 0; u < s.width; ++u) {
    const std::size_t i = std::size_t(v) * s.width + u;
    const Eigen::Vector3d d((u - s.cx) / s.fx, (v - s.cy) / s.fy, 1.0);
    double margin;
    // A vertical cylinder is a circle in the optical x-z plane.
    const Eigen::Vector3d dx(d.x(), 0, d.z());
    const double t = ray_sphere(Eigen::Vector3d::Zero(), dx, {0, 0, 1.5}, 0.2, &margin);
    if (std::abs(margin) < 1e-3 || !std::isfinite(t)) continue;
    EXPECT_NEAR(f.depth[i], t, 1e-3) << u;
  }
}

TEST(Caster, LabelsAndColoursPerObject) {
  const std::string yaml = std::string(kCamera) + R"(
objects:
  - {name: wall, class: wall, shape: {type: plane, size: [9, 9]}, pose: {position: [3, 0, 0], rotation_deg: [0, 90, 0]}, color: [10, 20, 30]}
  - {name: b1, class: box, shape: {type: box, size: [0.2, 0.2, 0.2]}, pose: {position: [1, 0.2, 0]}, color: [200, 0, 0]}
  - {name: b2, class: box, shape: {type: box, size: [0.2, 0.2, 0.2]}, pose: {position: [1, -0.2, 0]}}
)";
  const Frame f = render_scene(yaml);
  const auto at = [&](int u, int v) { return std::size_t(v) * 640 + u; };
  // b1 at world y = +0.2 is left of centre; u = cx - 0.2 / 1 * 580 (front face at x = 0.9).
  const std::size_t left = at(320 - 120, 240), right = at(320 + 120, 240), far = at(20, 20);
  EXPECT_EQ(f.instance_id[left], 2);
  EXPECT_EQ(f.instance_id[right], 3);
  EXPECT_EQ(f.class_id[left], 2);
  EXPECT_EQ(f.class_id[right], 2);  // same class, other instance
  EXPECT_EQ(f.instance_id[far], 1);
  EXPECT_EQ(f.rgb[left], (Rgb8{200, 0, 0}));
  EXPECT_EQ(f.rgb[far], (Rgb8{10, 20, 30}));
  EXPECT_NEAR(f.depth[left], 0.9, 1e-4);
}

TEST(Caster, OutOfRangeSurfacesKeepLabelsButReturnNoDepth) {
  const Frame f = render_scene(std::string(kCamera) +
                               "objects:\n  - {name: w, shape: {type: plane, size: [30, 30]}, "
                               "pose: {position: [6, 0, 0], rotation_deg: [0, 90, 0]}}\n");
  for (std::size_t i = 0; i < f.size(); ++i) {
    ASSERT_TRUE(std::isnan(f.depth[i]));
    ASSERT_TRUE(std::isnan(f.points[i].x()));
    ASSERT_EQ(f.instance_id[i], 1);
  }
}

TEST(Caster, EmptySceneAndObjectsBehindTheCameraGiveAnAllInvalidFrame) {
  for (const std::string& objects :
       {std::string("objects: []\n"),
        std::string("objects:\n  - {name: b, shape: {type: box, size: [1, 1, 1]}, pose: "
                    "{position: [-2, 0, 0]}}\n")}) {
    const Frame f = render_scene(std::string(kCamera) + objects);
    ASSERT_EQ(f.size(), 640u * 480u);
    for (std::size_t i = 0; i < f.size(); ++i) {
      ASSERT_TRUE(std::isnan(f.depth[i]));
      ASSERT_EQ(f.instance_id[i], 0);
    }
  }
}

TEST(Caster, QvgaIsTheVgaSensorBinned) {
  const std::string yaml = std::string("sensor: kinect-qvga\n") + kCamera +
                           "objects:\n  - {name: ball, shape: {type: sphere, radius: 0.3}, "
                           "pose: {position: [2.0, 0.1, -0.05]}}\n";
  const Frame f = render_scene(yaml);
  EXPECT_EQ(f.width(), 320);
  EXPECT_EQ(f.height(), 240);
  // The sphere's centre projects to (cx - 0.1/2 * 290, cy + 0.05/2 * 290) in QVGA.
  const int u = int(std::lround(159.5 + (-0.1 / 2.0) * 290)),
            v = int(std::lround(119.5 + 0.025 * 290));
  EXPECT_NEAR(f.depth[std::size_t(v) * 320 + u], 1.7, 2e-3);
}

bool same_bits(const void* a, const void* b, std::size_t n) {
  return std::memcmp(a, b, n) == 0;
}

TEST(Caster, OutputDoesNotDependOnTheThreadCount) {
  const std::string yaml = std::string(kCamera) + R"(
objects:
  - {name: wall, shape: {type: plane, size: [9, 9]}, pose: {position: [3, 0, 0], rotation_deg: [0, 90, 10]}}
  - {name: ball, shape: {type: sphere, radius: 0.3}, pose: {position: [2.0, 0.1, -0.05]}}
  - {name: ring, shape: {type: torus, major_radius: 0.3, minor_radius: 0.1}, pose: {position: [1.5, -0.5, 0.2], rotation_deg: [40, 0, 0]}}
)";
  const Frame a = render_scene(yaml, 0, {1});
  const Frame b = render_scene(yaml, 0, {2});
  const Frame c = render_scene(yaml, 0, {7});
  for (const Frame* o : {&b, &c}) {
    EXPECT_TRUE(same_bits(a.depth.data(), o->depth.data(), a.depth.size() * 4));
    EXPECT_TRUE(same_bits(a.points.data(), o->points.data(), a.points.size() * 12));
    EXPECT_TRUE(same_bits(a.normals.data(), o->normals.data(), a.normals.size() * 12));
    EXPECT_EQ(a.instance_id, o->instance_id);
    EXPECT_EQ(a.rgb, o->rgb);
  }
}

TEST(Caster, InstancedAndFlattenedStrategiesAgree) {
  const std::string yaml = std::string(kCamera) + R"(
frames: 3
objects:
  - {name: wall, shape: {type: plane, size: [9, 9]}, pose: {position: [3, 0, 0], rotation_deg: [0, 90, 10]}}
  - name: ring
    shape: {type: torus, major_radius: 0.3, minor_radius: 0.1}
    trajectory:
      - {t: 0, position: [1.5, -0.5, 0.2], rotation_deg: [40, 0, 0]}
      - {t: 0.1, position: [1.5, 0.5, 0.2], rotation_deg: [40, 0, 90]}
)";
  const Frame a = render_scene(yaml, 2, {0, CastStrategy::kInstanced});
  const Frame b = render_scene(yaml, 2, {0, CastStrategy::kFlattened});
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.instance_id[i] != b.instance_id[i]) {
      ++differ;
    } else if (std::isfinite(a.depth[i])) {
      EXPECT_NEAR(a.depth[i], b.depth[i], 1e-4);
    }
  }
  EXPECT_LT(differ, 20);  // float round-off at silhouettes only
}

/// A 1 m square wall in the plane world x = 2 (|y|, |z| <= 0.5), nothing else.
const char* kWallAtTwoMetres = R"(
objects:
  - name: wall
    shape: {type: plane, size: [1, 1]}
    pose: {position: [2, 0, 0], rotation_deg: [0, 90, 0]}
)";

TEST(Caster, SegmentsAreBlockedExactlyWhereTheyCrossTheWall) {
  SequenceRenderer r(parse_scene(std::string(kCamera) + kWallAtTwoMetres, "test.yaml", "."));
  r.caster().update(0.0);
  // Incoherent segments (random origins and directions, the case a coherent packet flag does
  // not suit), each checked against where it meets the plane x = 2.
  std::vector<Eigen::Vector3f> from, to;
  std::vector<std::uint8_t> valid, expected;
  std::uint64_t state = 12345;
  auto uniform = [&](float lo, float hi) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * float(state >> 40) * 0x1p-24f;
  };
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3f a(uniform(0, 4), uniform(-1, 1), uniform(-1, 1));
    const Eigen::Vector3f b(uniform(0, 4), uniform(-1, 1), uniform(-1, 1));
    const float s = (2 - a.x()) / (b.x() - a.x());  // where the line meets x = 2
    const Eigen::Vector3f hit = a + s * (b - a);
    // Keep clear of the wall's edges and of the segment's ends, where float rounding decides.
    if (std::abs(std::abs(hit.y()) - 0.5f) < 1e-3f || std::abs(std::abs(hit.z()) - 0.5f) < 1e-3f ||
        std::abs(a.x() - 2) < 1e-2f || std::abs(b.x() - 2) < 1e-2f)
      continue;
    from.push_back(a), to.push_back(b), valid.push_back(k % 7 != 0);
    expected.push_back(valid.back() && s > 0 && s < 1 && std::abs(hit.y()) < 0.5f &&
                       std::abs(hit.z()) < 0.5f);
  }
  std::vector<std::uint8_t> blocked;
  r.caster().occluded(from, to, valid, blocked);
  ASSERT_EQ(blocked.size(), expected.size());
  int crossing = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(blocked[i], expected[i]) << i;
    crossing += expected[i];
  }
  EXPECT_GT(crossing, 50);  // both outcomes are exercised
  EXPECT_LT(crossing, int(expected.size()) - 50);
}

TEST(Caster, OccludedTowardsATargetMatchesTheGeometry) {
  // Every pixel's "hit" is a point on the plane 3 m ahead (optical z = 3), the target sits at
  // the camera: segments through the 1 m wall at 2 m are blocked, and only those.
  SequenceRenderer r(parse_scene(std::string(kCamera) + kWallAtTwoMetres, "test.yaml", "."));
  r.caster().update(0.0);
  const SensorModel s = SensorModel::kinect_qvga();
  const Eigen::Isometry3d pose = r.world().camera_at(0.0);
  std::vector<Eigen::Vector3f> points(std::size_t(s.pixel_count()));
  std::vector<std::uint8_t> lit(points.size());
  for (int v = 0; v < s.height; ++v)
    for (int u = 0; u < s.width; ++u) {
      const std::size_t i = std::size_t(v) * s.width + u;
      points[i] = s.ray(float(u), float(v)) * 3.0f;
      lit[i] = (u + v) % 5 != 0;  // unlit pixels are not traced and stay unlit
    }
  const std::vector<std::uint8_t> before = lit;
  r.caster().occluded_towards(pose, Eigen::Vector3f::Zero(), s.width, s.height, points, lit);
  int blocked = 0;
  for (int v = 0; v < s.height; ++v)
    for (int u = 0; u < s.width; ++u) {
      const std::size_t i = std::size_t(v) * s.width + u;
      // Optical (x, y) on the plane z = 2 along the segment to the camera: world y = -x, z = -y.
      const Eigen::Vector3f at_wall = points[i] * (2.0f / 3.0f);
      if (std::abs(std::abs(at_wall.x()) - 0.5f) < 1e-2f ||
          std::abs(std::abs(at_wall.y()) - 0.5f) < 1e-2f)
        continue;  // the wall's edge
      const bool behind_wall = std::abs(at_wall.x()) < 0.5f && std::abs(at_wall.y()) < 0.5f;
      EXPECT_EQ(lit[i], before[i] && !behind_wall) << u << "," << v;
      blocked += before[i] && behind_wall;
    }
  EXPECT_GT(blocked, 1000);
}

}  // namespace
}  // namespace kinsim
