/// Exact normals against PCL NormalEstimation (kd-tree radius search) on a synthetic frame and
/// on PCL's own real frames, the PCD reader against pcl::io::loadPCDFile, and the PointNormal
/// writer against savePCDFileBinary. PCL's headers stay in this one translation unit.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>

#include <pcl/features/normal_3d.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "core/io/pcd_cloud.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/search/organized_search.hpp"
#include "harness/frame_cloud.hpp"
#include "render/sensor/noise_config.hpp"
#include "render/scene/scene_spec.hpp"
#include "render/sensor/sensor_model.hpp"
#include "render/sequence/sequence_renderer.hpp"
#include "tests/core/synthetic_cloud.hpp"

namespace {

using kinsim::core::OrganizedCloud;

std::string data(const std::string& name) {
  return std::string(KINSIM_TEST_DATA_DIR) + "/" + name;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const OrganizedCloud& cloud) {
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  out->width = cloud.width;
  out->height = cloud.height;
  out->is_dense = false;
  out->resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    (*out)[i] = pcl::PointXYZ(cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z());
  out->width = cloud.width;
  out->height = cloud.height;
  out->sensor_origin_ =
      Eigen::Vector4f(cloud.viewpoint.x(), cloud.viewpoint.y(), cloud.viewpoint.z(), 0.0f);
  return out;
}

/// A fixed subset of query pixels (all pixels are candidates, invalid ones included).
std::vector<int> query_indices(std::size_t size, std::size_t count) {
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> pick(0, int(size) - 1);
  std::vector<int> indices(count);
  for (auto& i : indices) i = pick(rng);
  return indices;
}

/// Checks the agreement floors for our normals at the queries (entry k of `normals`
/// and `curvature` belongs to queries[k]) against PCL's.
void expect_agreement(const pcl::PointCloud<pcl::Normal>& expected,
                      const std::vector<Eigen::Vector3f>& normals,
                      const std::vector<float>& curvature, const std::string& what) {
  std::size_t finite = 0, close = 0, nan_mismatch = 0, far = 0;
  double worst = 0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const pcl::Normal& e = expected[k];
    const bool pcl_nan = !std::isfinite(e.normal_x);
    const bool our_nan = !normals[k].allFinite() || !std::isfinite(curvature[k]);
    if (pcl_nan || our_nan) {
      nan_mismatch += pcl_nan != our_nan;
      continue;
    }
    ++finite;
    const double d =
        std::max({std::abs(e.normal_x - normals[k].x()), std::abs(e.normal_y - normals[k].y()),
                  std::abs(e.normal_z - normals[k].z()), std::abs(e.curvature - curvature[k])});
    worst = std::max(worst, d);
    close += d <= 1e-4;
    far += d > 1e-2;
  }
  std::printf("%s: %zu finite, %.4f%% within 1e-4, max diff %.3g, NaN mismatches %zu\n",
              what.c_str(), finite, 100.0 * close / std::max<std::size_t>(1, finite), worst,
              nan_mismatch);
  EXPECT_GT(finite, expected.size() / 3) << what;
  EXPECT_EQ(nan_mismatch, 0u) << what;
  EXPECT_EQ(far, 0u) << what;
  EXPECT_GE(double(close), 0.999 * double(finite)) << what;
}

/// Runs PCL and both of our exact paths (the search-based one and the organized footprint
/// scan of the whole frame) on the same queries.
void compare_with_pcl(const OrganizedCloud& cloud, const std::string& name) {
  const auto pcl_cloud = to_pcl(cloud);
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(pcl_cloud);
  const std::vector<int> queries = query_indices(cloud.size(), 3000);
  const kinsim::core::OrganizedWindowSearch search(cloud);
  for (const float r : {0.01f, 0.02f, 0.03f, 0.05f}) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(pcl_cloud);
    ne.setSearchMethod(tree);
    /// Our radius is a float; handing PCL the same value widened keeps r² bit-identical.
    ne.setRadiusSearch(double(r));
    ne.setIndices(std::make_shared<pcl::Indices>(queries.begin(), queries.end()));
    pcl::PointCloud<pcl::Normal> expected;
    ne.compute(expected);
    char label[64];
    std::snprintf(label, sizeof label, "%s r=%.0fcm", name.c_str(), r * 100);

    const auto listed =
        kinsim::core::estimate_normals(cloud.points, search, r, cloud.viewpoint, queries);
    expect_agreement(expected, listed.normals, listed.curvature, std::string(label) + " (search)");

    kinsim::core::NormalOptions options;
    options.radius = r;
    const auto frame = kinsim::core::estimate_normals(cloud, options);
    std::vector<Eigen::Vector3f> normals;
    std::vector<float> curvature;
    for (const int q : queries) {
      normals.push_back(frame.normals[q]);
      curvature.push_back(frame.curvature[q]);
    }
    expect_agreement(expected, normals, curvature, std::string(label) + " (organized)");
  }
}

/// Our reader against PCL's, point for point; returns the cloud for the normal comparison.
OrganizedCloud load_real(const std::string& file) {
  pcl::PointCloud<pcl::PointXYZ> expected;
  EXPECT_EQ(pcl::io::loadPCDFile(data(file), expected), 0);
  const kinsim::core::PcdCloud pcd = kinsim::core::read_pcd(data(file));
  EXPECT_EQ(pcd.width, int(expected.width));
  EXPECT_EQ(pcd.height, int(expected.height));
  EXPECT_EQ(pcd.points.size(), expected.size());
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < std::min(pcd.points.size(), expected.size()); ++i) {
    const Eigen::Vector3f e = expected[i].getVector3fMap();
    const bool same = (e.array() == pcd.points[i].array()).all() ||
                      (!e.allFinite() && !pcd.points[i].allFinite());
    mismatches += !same;
  }
  EXPECT_EQ(mismatches, 0u) << file;
  for (int k = 0; k < 3; ++k) EXPECT_EQ(pcd.viewpoint[k], expected.sensor_origin_[k]);
  return kinsim::core::to_organized_cloud(pcd);
}

TEST(NormalsPcl, SyntheticFrameMatchesNormalEstimation) {
  compare_with_pcl(kinsim::testing::synthetic_frame(), "synthetic");
}

TEST(NormalsPcl, TableSceneMatchesNormalEstimation) {
  compare_with_pcl(load_real("table_scene_mug_stereo_textured.pcd"), "table_scene");
}

TEST(NormalsPcl, Office1MatchesNormalEstimation) {
  compare_with_pcl(load_real("office1.pcd"), "office1");
}

/// Frame 0 of a scene from scenes/, rendered at VGA with the Kinect noise model on: the noisy,
/// often ill-conditioned neighbourhoods where PCL's own float rounding decides the last digits.
OrganizedCloud noisy_rendered(const std::string& scene) {
  kinsim::SceneSpec spec =
      kinsim::load_scene(std::string(KINSIM_SOURCE_DIR) + "/scenes/" + scene + ".yaml");
  spec.sensor = *kinsim::SensorModel::preset("kinect-vga");
  spec.noise = *kinsim::NoiseConfig::preset("kinect");
  return kinsim::harness::organized_cloud(kinsim::SequenceRenderer(spec).render(0));
}

TEST(NormalsPcl, NoisyRenderedDefaultSceneMatchesNormalEstimation) {
  compare_with_pcl(noisy_rendered("default"), "rendered default (noise kinect)");
}

TEST(NormalsPcl, NoisyRenderedTabletopMatchesNormalEstimation) {
  compare_with_pcl(noisy_rendered("tabletop"), "rendered tabletop (noise kinect)");
}

TEST(NormalsPcl, WriterIsByteCompatibleWithSavePCDFileBinary) {
  const OrganizedCloud cloud = kinsim::testing::synthetic_frame(32, 24);
  kinsim::core::NormalOptions options;
  options.radius = 0.05f;
  const auto normals = kinsim::core::estimate_normals(cloud, options);
  pcl::PointCloud<pcl::PointNormal> expected;
  expected.width = cloud.width;
  expected.height = cloud.height;
  expected.is_dense = false;
  expected.resize(cloud.size());
  expected.width = cloud.width;
  expected.height = cloud.height;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    auto& p = expected[i];
    p.getVector3fMap() = cloud.points[i];
    p.getNormalVector3fMap() = normals.normals[i];
    p.curvature = normals.curvature[i];
  }
  const std::string theirs = ::testing::TempDir() + "kinsim_pcl_point_normal.pcd";
  const std::string mine = ::testing::TempDir() + "kinsim_core_point_normal.pcd";
  ASSERT_EQ(pcl::io::savePCDFileBinary(theirs, expected), 0);
  kinsim::core::write_point_normal_pcd(mine, cloud.width, cloud.height, cloud.points, normals);
  auto slurp = [](const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  EXPECT_EQ(slurp(mine), slurp(theirs));
  std::remove(theirs.c_str());
  std::remove(mine.c_str());
}

}  // namespace
