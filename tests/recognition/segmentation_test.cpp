#include "recognition/segmentation/segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "harness/frame_cloud.hpp"
#include "recognition/segmentation/plane_prism.hpp"
#include "render/scene/scene_spec.hpp"
#include "render/scene/world.hpp"
#include "render/sequence/sequence_renderer.hpp"

namespace kinsim::recognition {
namespace {

/// scenes/tabletop.yaml (five objects on a table, a wall behind, the floor below) with the
/// Kinect's noise.
struct Tabletop {
  Frame frame;
  std::set<int> objects;  ///< instance ids of the objects standing on the table
  int table = 0;          ///< instance id of the table top
};

const Tabletop& tabletop() {
  static const Tabletop t = [] {
    Tabletop t;
    SceneSpec spec = load_scene(std::string(KINSIM_SOURCE_DIR) + "/scenes/tabletop.yaml");
    // The per-pixel model the clustering tolerances are tuned on (docs/noise-model.md).
    spec.noise = *NoiseConfig::preset("kinect-white");
    SequenceRenderer renderer(spec, {1, CastStrategy::kInstanced});
    t.frame = renderer.render(0);
    for (const WorldObject& o : renderer.world().objects()) {
      if (o.name == "table_top") t.table = o.instance_id;
      if (o.class_name != "table" && o.class_name != "floor" && o.class_name != "wall")
        t.objects.insert(o.instance_id);
    }
    return t;
  }();
  return t;
}

/// The instance most of the cluster's pixels show, and that share.
std::pair<int, double> majority(const Frame& f, const std::vector<std::uint32_t>& indices) {
  std::map<int, int> counts;
  for (const std::uint32_t i : indices) ++counts[f.instance_id[i]];
  std::pair<int, int> best{0, 0};
  for (const auto& [id, n] : counts)
    if (n > best.second) best = {id, n};
  return {best.first, double(best.second) / double(indices.size())};
}

SegmentationOptions on_table() {
  SegmentationOptions o;
  o.objects_on_plane = true;
  return o;
}

TEST(Segmentation, TabletopObjectsAreOneClusterEach) {
  const Tabletop& t = tabletop();
  const Segmentation s = segment_objects(harness::organized_cloud(t.frame), on_table());
  ASSERT_TRUE(s.plane.has_value());
  EXPECT_EQ(majority(t.frame, s.plane_indices).first, t.table);
  EXPECT_GT(majority(t.frame, s.plane_indices).second, 0.9);
  ASSERT_EQ(s.clusters.size(), t.objects.size());
  std::set<int> found;
  for (std::size_t k = 0; k < s.clusters.size(); ++k) {
    const auto [id, share] = majority(t.frame, s.clusters[k].indices);
    EXPECT_GT(share, 0.95) << "cluster " << k;
    EXPECT_TRUE(t.objects.count(id)) << "cluster " << k << " is mostly instance " << id;
    found.insert(id);
    if (k > 0) {
      EXPECT_GE(s.clusters[k - 1].indices.size(), s.clusters[k].indices.size());
    }
  }
  EXPECT_EQ(found, t.objects);
}

TEST(Segmentation, ClusterCentroidAndBoundsAreThoseOfItsPoints) {
  const Tabletop& t = tabletop();
  const Segmentation s = segment_objects(harness::organized_cloud(t.frame), on_table());
  for (const ObjectCluster& c : s.clusters) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const std::uint32_t i : c.indices) {
      const Eigen::Vector3f& p = t.frame.points[i];
      sum += p.cast<double>();
      EXPECT_TRUE(c.bounds.contains(p));
    }
    EXPECT_LT(((sum / double(c.indices.size())).cast<float>() - c.centroid).norm(), 1e-5f);
    EXPECT_TRUE(std::is_sorted(c.indices.begin(), c.indices.end()));
  }
}

TEST(Segmentation, WithoutThePrismTheWallIsAClusterToo) {
  const Tabletop& t = tabletop();
  const Segmentation s = segment_objects(harness::organized_cloud(t.frame), SegmentationOptions{});
  EXPECT_GT(s.clusters.size(), t.objects.size());
  std::set<int> ids;
  for (const ObjectCluster& c : s.clusters) ids.insert(majority(t.frame, c.indices).first);
  for (const int id : t.objects) EXPECT_TRUE(ids.count(id)) << "instance " << id;
}

TEST(Segmentation, SameResultForAnyThreadCountAndRun) {
  const core::OrganizedCloud cloud = harness::organized_cloud(tabletop().frame);
  SegmentationOptions o = on_table();
  o.threads = 1;
  const Segmentation a = segment_objects(cloud, o);
  o.threads = 2;
  const Segmentation b = segment_objects(cloud, o);
  const Segmentation c = segment_objects(cloud, o);
  for (const Segmentation* x : {&b, &c}) {
    ASSERT_EQ(a.plane_indices, x->plane_indices);
    ASSERT_EQ(*a.plane, *x->plane);
    ASSERT_EQ(a.clusters.size(), x->clusters.size());
    for (std::size_t k = 0; k < a.clusters.size(); ++k)
      EXPECT_EQ(a.clusters[k].indices, x->clusters[k].indices);
  }
}

/// How far `plane` lies from the table top's true plane at the top's centre, and the angle
/// between their normals (rad).
std::pair<double, double> off_table_top(const Eigen::Vector4f& plane) {
  const Frame& f = tabletop().frame;
  const Eigen::Isometry3d camera_from_world = f.world_from_camera.inverse();
  const Eigen::Vector3d centre = camera_from_world * Eigen::Vector3d(1.1, 0, 0.74);
  const Eigen::Vector3d up = camera_from_world.linear() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d n = plane.head<3>().cast<double>();
  return {std::abs(n.dot(centre) + plane[3]), std::acos(std::min(1.0, std::abs(n.dot(up))))};
}

TEST(Segmentation, SeedPicksTheSamplesNotTheAnswer) {
  const core::OrganizedCloud cloud = harness::organized_cloud(tabletop().frame);
  SegmentationOptions o = on_table();
  const Segmentation a = segment_objects(cloud, o);
  o.seed = 987654321987ull;
  const Segmentation b = segment_objects(cloud, o);
  ASSERT_TRUE(a.plane.has_value() && b.plane.has_value());
  // Both are the table top (scenes/tabletop.yaml: its top at z = 0.74 m): within the inlier
  // band over the whole top (0.72 m from its centre to its corners).
  for (const Segmentation* s : {&a, &b}) {
    const auto [offset, tilt] = off_table_top(*s->plane);
    EXPECT_LT(offset + 0.72 * std::tan(tilt), o.plane_distance) << offset << " m, " << tilt;
  }
  EXPECT_EQ(a.clusters.size(), b.clusters.size());
}

/// A 100 x 80 grid: a plane z = 2 seen from the origin, with two boxes standing 10 cm in front
/// of it, far apart: the plane, its inliers and the two clusters are known exactly.
TEST(Segmentation, AnalyticPlaneAndTwoBoxes) {
  core::OrganizedCloud cloud;
  cloud.width = 100, cloud.height = 80;
  std::set<std::uint32_t> box_a, box_b;
  for (int v = 0; v < cloud.height; ++v)
    for (int u = 0; u < cloud.width; ++u) {
      const std::uint32_t i = std::uint32_t(v * cloud.width + u);
      Eigen::Vector3f p(0.01f * float(u - 50), 0.01f * float(v - 40), 2.0f);
      if (u >= 10 && u < 20 && v >= 10 && v < 20) p.z() = 1.9f, box_a.insert(i);
      if (u >= 70 && u < 85 && v >= 50 && v < 60) p.z() = 1.85f, box_b.insert(i);
      cloud.points.push_back(p);
    }
  const Segmentation s = segment_objects(cloud, {});
  ASSERT_TRUE(s.plane.has_value());
  EXPECT_NEAR((*s.plane)[2], -1.0f, 1e-5f);  // facing the sensor at the origin
  EXPECT_NEAR((*s.plane)[3], 2.0f, 1e-5f);
  EXPECT_EQ(s.plane_indices.size(), cloud.size() - box_a.size() - box_b.size());
  ASSERT_EQ(s.clusters.size(), 2u);
  EXPECT_EQ(std::set<std::uint32_t>(s.clusters[0].indices.begin(), s.clusters[0].indices.end()),
            box_b);
  EXPECT_EQ(std::set<std::uint32_t>(s.clusters[1].indices.begin(), s.clusters[1].indices.end()),
            box_a);
  EXPECT_NEAR(s.clusters[1].centroid.z(), 1.9f, 1e-6f);

  SegmentationOptions big;
  big.min_cluster_size = 120;  // box_a has 100 points, box_b 150
  EXPECT_EQ(segment_objects(cloud, big).clusters.size(), 1u);
  SegmentationOptions no_plane;
  no_plane.remove_plane = false;
  const Segmentation all = segment_objects(cloud, no_plane);
  EXPECT_FALSE(all.plane.has_value());
  EXPECT_EQ(all.clusters.size(), 3u);  // the plane's points are a cluster of their own
}

TEST(Segmentation, RejectsOptionsOutOfRange) {
  core::OrganizedCloud cloud;
  SegmentationOptions o;
  o.cluster_tolerance = 0;
  EXPECT_THROW(segment_objects(cloud, o), std::invalid_argument);
  o = {};
  o.min_cluster_size = 0;
  EXPECT_THROW(segment_objects(cloud, o), std::invalid_argument);
  o = {};
  o.plane_distance = -1;
  EXPECT_THROW(segment_objects(cloud, o), std::invalid_argument);
}

TEST(PlanePrism, KeepsWhatStandsOverTheHull) {
  // The plane z = 0 with its normal up; inliers on the unit square's corners and inside it.
  const std::vector<Eigen::Vector3f> square = {{0, 0, 0}, {1, 0, 0},       {1, 1, 0},
                                               {0, 1, 0}, {0.5f, 0.5f, 0}, {0.2f, 0.7f, 0}};
  const PlanePrism prism(Eigen::Vector4f(0, 0, 1, 0), square, 0.0, 0.5);
  EXPECT_EQ(prism.hull().size(), 4u);
  EXPECT_TRUE(prism.contains({0.5f, 0.5f, 0.1f}));
  EXPECT_TRUE(prism.contains({0.99f, 0.01f, 0.5f}));
  EXPECT_FALSE(prism.contains({0.5f, 0.5f, 0.6f}));   // too high
  EXPECT_FALSE(prism.contains({0.5f, 0.5f, -0.1f}));  // below the plane
  EXPECT_FALSE(prism.contains({1.1f, 0.5f, 0.1f}));   // beside the hull
  EXPECT_FALSE(PlanePrism(Eigen::Vector4f(0, 0, 1, 0), {{0, 0, 0}, {1, 1, 0}}, 0, 1)
                   .contains({0.5f, 0.5f, 0.1f}));  // no hull from two points
}

/// The clusters of one segmentation, each a sorted pixel list, in a canonical order.
std::vector<std::vector<std::uint32_t>> cluster_sets(const Segmentation& s) {
  std::vector<std::vector<std::uint32_t>> c;
  for (const ObjectCluster& k : s.clusters) c.push_back(k.indices);
  std::sort(c.begin(), c.end());
  return c;
}

TEST(Segmentation, ImageWindowSearchGivesTheKdTreesClusters) {
  // The VGA frame with the prism at the default and at a wide tolerance, and without it (then
  // the wall and floor are clusters too, near and far): PCL's kd-tree and the window search
  // must link exactly the same points.
  const core::OrganizedCloud cloud = harness::organized_cloud(tabletop().frame);
  for (const bool prism : {true, false})
    for (const double tolerance : {0.02, 0.05}) {
      if (!prism && tolerance > 0.02) continue;  // the kd-tree takes long on the whole room
      SegmentationOptions o = prism ? on_table() : SegmentationOptions{};
      o.cluster_tolerance = tolerance;
      o.min_cluster_size = 1;
      const Segmentation window = segment_objects(cloud, o);
      o.kd_tree_clusters = true;
      const Segmentation tree = segment_objects(cloud, o);
      ASSERT_GT(window.clusters.size(), 1u);
      EXPECT_EQ(cluster_sets(window), cluster_sets(tree))
          << "prism " << prism << ", tolerance " << tolerance;
      for (std::size_t k = 0; k < window.clusters.size(); ++k) {
        EXPECT_EQ(window.clusters[k].indices, tree.clusters[k].indices) << "cluster " << k;
        EXPECT_EQ(window.clusters[k].centroid, tree.clusters[k].centroid);
      }
    }
}

TEST(Segmentation, ImageWindowSearchKeepsTheSizeLimits) {
  const core::OrganizedCloud cloud = harness::organized_cloud(tabletop().frame);
  SegmentationOptions o = on_table();
  o.min_cluster_size = 1;
  const Segmentation all = segment_objects(cloud, o);
  ASSERT_GE(all.clusters.size(), 3u);
  const std::size_t largest = all.clusters.front().indices.size();
  const std::size_t second = all.clusters[1].indices.size();
  o.min_cluster_size = int(second);
  o.max_cluster_size = int(largest) - 1;
  for (const bool tree : {false, true}) {
    o.kd_tree_clusters = tree;
    const Segmentation s = segment_objects(cloud, o);
    ASSERT_FALSE(s.clusters.empty());
    for (const ObjectCluster& c : s.clusters) {
      EXPECT_GE(c.indices.size(), second);
      EXPECT_LT(c.indices.size(), largest);
    }
    EXPECT_EQ(s.clusters.front().indices, all.clusters[1].indices);
  }
}

TEST(Segmentation, PlaneFromASampleIsTheTableTopAsFromAllPoints) {
  // A VGA frame has about 300 000 points; RANSAC on 20 000 of them must find the table top as
  // well as RANSAC on all of them, and the same objects on it.
  const core::OrganizedCloud cloud = harness::organized_cloud(tabletop().frame);
  SegmentationOptions o = on_table();
  const Segmentation sampled = segment_objects(cloud, o);
  o.plane_samples = 0;
  const Segmentation full = segment_objects(cloud, o);
  ASSERT_TRUE(sampled.plane && full.plane);
  ASSERT_GT(full.plane_indices.size(), 20000u);  // the sample was a real subset
  for (const Segmentation* s : {&sampled, &full}) {
    const auto [offset, tilt] = off_table_top(*s->plane);
    EXPECT_LT(offset + 0.72 * std::tan(tilt), o.plane_distance)
        << (s == &full ? "all points: " : "sample: ") << offset << " m, " << tilt;
  }
  EXPECT_GT(double(sampled.plane_indices.size()), 0.95 * double(full.plane_indices.size()));
  EXPECT_TRUE(std::is_sorted(sampled.plane_indices.begin(), sampled.plane_indices.end()));
  ASSERT_EQ(sampled.clusters.size(), full.clusters.size());
  for (std::size_t k = 0; k < full.clusters.size(); ++k) {
    const auto [id, share] = majority(tabletop().frame, sampled.clusters[k].indices);
    EXPECT_EQ(id, majority(tabletop().frame, full.clusters[k].indices).first);
    EXPECT_GT(share, 0.95);
  }
}

}  // namespace
}  // namespace kinsim::recognition
