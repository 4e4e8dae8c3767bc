/// VFH (pcl-compatible mode) and CVFH against PCL's VFHEstimation and CVFHEstimation on the
/// same points, normals and clusters: objects of a rendered tabletop frame, PCL's real milk
/// carton (voxelized and with normals as PCL's own CVFH test makes them) and bun0; PCL's
/// published signature counts; and the VFH writer against savePCDFileBinary. PCL's headers stay
/// in this one translation unit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <pcl/features/cvfh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/vfh.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "core/features/vfh.hpp"
#include "core/io/pcd_cloud.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/search/organized_search.hpp"

namespace {

using kinsim::core::VfhSignature;

/// A cloud with normals and curvature, a cluster of it, and the same in PCL's types.
struct Scene {
  std::string name;
  std::vector<Eigen::Vector3f> points, normals;
  std::vector<float> curvature;
  std::vector<int> cluster;
  pcl::PointCloud<pcl::PointXYZ>::Ptr pcl_points;
  pcl::PointCloud<pcl::Normal>::Ptr pcl_normals;
  pcl::IndicesPtr pcl_cluster;
};

void to_pcl(Scene& s) {
  s.pcl_points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  s.pcl_normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  s.pcl_points->resize(s.points.size());
  s.pcl_normals->resize(s.points.size());
  bool finite_points = true, finite_normals = true;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Eigen::Vector3f &p = s.points[i], &n = s.normals[i];
    (*s.pcl_points)[i] = pcl::PointXYZ(p.x(), p.y(), p.z());
    (*s.pcl_normals)[i] = pcl::Normal(n.x(), n.y(), n.z(), s.curvature[i]);
    finite_points = finite_points && p.allFinite();
    finite_normals = finite_normals && n.allFinite();
  }
  s.pcl_points->is_dense = finite_points;
  s.pcl_normals->is_dense = finite_normals;
  s.pcl_cluster = std::make_shared<pcl::Indices>(s.cluster.begin(), s.cluster.end());
}

/// The tabletop scene rendered by kinsim, our exact normals at 2 cm, and the points of one
/// object instance (label) as the cluster.
Scene rendered_object(std::uint32_t instance, const std::string& name) {
  static const std::string dir = ::testing::TempDir() + "kinsim_global_descriptors_render";
  static const bool rendered = [] {
    std::filesystem::remove_all(dir);
    const std::string cmd = std::string(KINSIM_BINARY) + " render " + KINSIM_SOURCE_DIR +
                            "/scenes/tabletop.yaml --out " + dir + " --no-preview >/dev/null";
    return std::system(cmd.c_str()) == 0;
  }();
  EXPECT_TRUE(rendered);
  const kinsim::core::PcdCloud pcd = kinsim::core::read_pcd(dir + "/cloud/000000.pcd");
  const kinsim::core::OrganizedCloud cloud = kinsim::core::to_organized_cloud(pcd);
  kinsim::core::NormalOptions options;
  options.radius = 0.02f;
  const kinsim::core::NormalCloud normals = kinsim::core::estimate_normals(cloud, options);
  Scene s;
  s.name = name;
  s.points = cloud.points;
  s.normals = normals.normals;
  s.curvature = normals.curvature;
  for (std::size_t i = 0; i < pcd.labels.size(); ++i)
    if (pcd.labels[i] == instance && cloud.valid(i)) s.cluster.push_back(int(i));
  EXPECT_GT(s.cluster.size(), 100u) << name;
  to_pcl(s);
  return s;
}

/// PCL's CVFH test input: milk.pcd through a 5 mm VoxelGrid, PCL normals at 2 cm.
Scene milk() {
  auto raw = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  EXPECT_EQ(pcl::io::loadPCDFile(std::string(KINSIM_TEST_DATA_DIR) + "/milk.pcd", *raw), 0);
  auto voxels = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(raw);
  grid.setLeafSize(0.005f, 0.005f, 0.005f);
  grid.filter(*voxels);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(voxels);
  ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>(false));
  ne.setRadiusSearch(0.02);
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);
  Scene s;
  s.name = "milk";
  for (std::size_t i = 0; i < voxels->size(); ++i) {
    s.points.push_back((*voxels)[i].getVector3fMap());
    s.normals.push_back(normals[i].getNormalVector3fMap());
    s.curvature.push_back(normals[i].curvature);
    s.cluster.push_back(int(i));
  }
  to_pcl(s);
  return s;
}

/// bun0.pcd with normals from PCL's k = 10 search, as PCL's CVFHEstimation test makes them.
Scene bun0_k10() {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  EXPECT_EQ(pcl::io::loadPCDFile(std::string(KINSIM_TEST_DATA_DIR) + "/bun0.pcd", *cloud), 0);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(cloud);
  ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>(false));
  ne.setKSearch(10);
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);
  Scene s;
  s.name = "bun0";
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    s.points.push_back((*cloud)[i].getVector3fMap());
    s.normals.push_back(normals[i].getNormalVector3fMap());
    s.curvature.push_back(normals[i].curvature);
    s.cluster.push_back(int(i));
  }
  to_pcl(s);
  return s;
}

/// Largest |ours − PCL| over every bin of every signature; counts bins that are not
/// bit-identical.
double max_difference(const std::vector<VfhSignature>& ours,
                      const pcl::PointCloud<pcl::VFHSignature308>& theirs, std::size_t& inexact) {
  double worst = 0;
  inexact = 0;
  for (std::size_t k = 0; k < ours.size(); ++k)
    for (std::size_t b = 0; b < 308; ++b) {
      const float a = ours[k][b], e = theirs[k].histogram[b];
      inexact += a != e;
      worst = std::max(worst, std::isnan(a) != std::isnan(e) ? INFINITY : double(std::abs(a - e)));
    }
  return worst;
}

/// One VFH settings case, applied to both estimators.
struct VfhCase {
  const char* what;
  bool normalize_bins = true, normalize_distances = false, size_component = false;
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  bool given_frame = false;  ///< centroid and normal handed in
};

void expect_vfh_matches(const Scene& s, const VfhCase& c) {
  kinsim::core::VfhOptions options;
  options.normalize_bins = c.normalize_bins;
  options.normalize_distances = c.normalize_distances;
  options.size_component = c.size_component;
  options.viewpoint = c.viewpoint;
  pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
  vfh.setInputCloud(s.pcl_points);
  vfh.setInputNormals(s.pcl_normals);
  vfh.setIndices(s.pcl_cluster);
  vfh.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  vfh.setNormalizeBins(c.normalize_bins);
  vfh.setNormalizeDistance(c.normalize_distances);
  vfh.setFillSizeComponent(c.size_component);
  vfh.setViewPoint(c.viewpoint.x(), c.viewpoint.y(), c.viewpoint.z());
  if (c.given_frame) {
    /// A frame near the cluster's own: its first point, the normal tilted off the z axis.
    const Eigen::Vector3f centroid = s.points[s.cluster[0]] + Eigen::Vector3f(0.01f, 0, 0);
    const Eigen::Vector3f normal = Eigen::Vector3f(0.2f, -0.1f, -1.0f).normalized();
    options.centroid = centroid;
    options.normal = normal;
    vfh.setUseGivenCentroid(true);
    vfh.setCentroidToUse(centroid);
    vfh.setUseGivenNormal(true);
    vfh.setNormalToUse(normal);
  }
  pcl::PointCloud<pcl::VFHSignature308> expected;
  vfh.compute(expected);
  const VfhSignature ours = kinsim::core::compute_vfh(s.points, s.normals, s.cluster, options);
  ASSERT_EQ(expected.size(), 1u);
  std::size_t inexact = 0;
  const double worst = max_difference({ours}, expected, inexact);
  std::printf("%s VFH %s, %zu points: max abs diff %.3g, %zu of 308 bins not bit-identical\n",
              s.name.c_str(), c.what, s.cluster.size(), worst, inexact);
  EXPECT_LE(worst, 1e-3) << s.name << " " << c.what;
}

void expect_vfh_cases(const Scene& s) {
  expect_vfh_matches(s, {"defaults"});
  VfhCase sized{"counts, size in cm, viewpoint off the origin"};
  sized.normalize_bins = false;
  sized.size_component = true;
  sized.viewpoint = Eigen::Vector3f(0.3f, -0.2f, 0.1f);
  expect_vfh_matches(s, sized);
  VfhCase scaled{"normalized distances"};
  scaled.normalize_distances = scaled.size_component = true;
  expect_vfh_matches(s, scaled);
  scaled.what = "normalized distances, given centroid and normal";
  scaled.given_frame = true;
  expect_vfh_matches(s, scaled);
}

/// CVFH on both sides with the same settings; returns the signature count.
std::size_t expect_cvfh_matches(const Scene& s, const kinsim::core::CvfhOptions& options,
                                const char* what) {
  pcl::CVFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> cvfh;
  cvfh.setInputCloud(s.pcl_points);
  cvfh.setInputNormals(s.pcl_normals);
  cvfh.setIndices(s.pcl_cluster);
  cvfh.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>(false));
  cvfh.setClusterTolerance(options.cluster_tolerance);
  cvfh.setRadiusNormals(options.normal_radius);
  cvfh.setCurvatureThreshold(options.curvature_threshold);
  cvfh.setEPSAngleThreshold(options.angle_threshold);
  cvfh.setMinPoints(options.min_points);
  cvfh.setNormalizeBins(options.normalize_bins);
  pcl::PointCloud<pcl::VFHSignature308> expected;
  cvfh.compute(expected);
  std::vector<Eigen::Vector3f, Eigen::aligned_allocator<Eigen::Vector3f>> centroids, normals;
  cvfh.getCentroidClusters(centroids);
  cvfh.getCentroidNormalClusters(normals);

  const kinsim::core::CvfhResult ours =
      kinsim::core::compute_cvfh(s.points, s.normals, s.curvature, s.cluster, options);
  EXPECT_EQ(ours.signatures.size(), expected.size()) << s.name << " " << what;
  if (ours.signatures.size() != expected.size()) return ours.signatures.size();
  std::size_t inexact = 0;
  const double worst = max_difference(ours.signatures, expected, inexact);
  double frame = 0;
  for (std::size_t k = 0; k < ours.regions.size() && k < normals.size(); ++k)
    frame = std::max({frame, double((ours.regions[k].centroid - centroids[k]).norm()),
                      double((ours.regions[k].normal - normals[k]).norm())});
  std::printf(
      "%s CVFH %s, %zu points: %zu signatures (%zu regions), max abs diff %.3g, %zu bins not "
      "bit-identical, region frames within %.2g\n",
      s.name.c_str(), what, s.cluster.size(), expected.size(), ours.regions.size(), worst, inexact,
      frame);
  EXPECT_LE(worst, 1e-3) << s.name << " " << what;
  if (!ours.regions.empty()) {
    EXPECT_EQ(ours.regions.size(), normals.size()) << s.name;
    EXPECT_LE(frame, 1e-5) << s.name << " " << what;
  }
  return ours.signatures.size();
}

TEST(GlobalDescriptorsPcl, RenderedObjectsMatchVfhEstimation) {
  for (const auto& [instance, name] :
       {std::pair<std::uint32_t, const char*>{9, "cereal box"}, {8, "mug"}, {10, "orange"}})
    expect_vfh_cases(rendered_object(instance, name));
}

TEST(GlobalDescriptorsPcl, RealCloudsMatchVfhEstimation) {
  expect_vfh_cases(milk());
  expect_vfh_cases(bun0_k10());
}

TEST(GlobalDescriptorsPcl, RenderedObjectsMatchCvfhEstimation) {
  kinsim::core::CvfhOptions options;
  options.normal_radius = 0.02f;
  for (const auto& [instance, name] :
       {std::pair<std::uint32_t, const char*>{9, "cereal box"}, {8, "mug"}, {11, "funnel"}}) {
    const Scene s = rendered_object(instance, name);
    EXPECT_GE(expect_cvfh_matches(s, options, "normal radius 2 cm"), 1u);
    /// No region can be stable: one signature centred on the whole frame, as PCL does.
    kinsim::core::CvfhOptions none = options;
    none.min_points = s.cluster.size() + 1;
    EXPECT_EQ(expect_cvfh_matches(s, none, "no stable region"), 1u);
  }
}

TEST(GlobalDescriptorsPcl, MilkGivesPclsTwoCvfhSignatures) {
  /// test/features/test_cvfh_estimation.cpp: tolerance 3 leaves, angle 0.13, curvature 0.025,
  /// normal radius 4 leaves, raw counts → 2 signatures.
  const Scene s = milk();
  kinsim::core::CvfhOptions options;
  options.cluster_tolerance = 0.015f;
  options.angle_threshold = 0.13f;
  options.curvature_threshold = 0.025f;
  options.normal_radius = 0.02f;
  options.normalize_bins = false;
  EXPECT_EQ(expect_cvfh_matches(s, options, "PCL's test settings"), 2u);
  options.normalize_bins = true;
  expect_cvfh_matches(s, options, "PCL's test settings, normalized bins");
  expect_cvfh_matches(s, kinsim::core::CvfhOptions{}, "defaults");
}

TEST(GlobalDescriptorsPcl, Bun0GivesPclsOneCvfhSignature) {
  /// test_cvfh_estimation.cpp: bun0 with k = 10 normals and CVFH's defaults → 1 signature.
  EXPECT_EQ(expect_cvfh_matches(bun0_k10(), kinsim::core::CvfhOptions{}, "defaults"), 1u);
}

TEST(GlobalDescriptorsPcl, VfhWriterIsByteCompatibleWithSavePCDFileBinary) {
  std::vector<VfhSignature> ours(4);
  float v = 0.0f;
  for (auto& s : ours)
    for (float& x : s) x = (v += 0.29f);
  pcl::PointCloud<pcl::VFHSignature308> expected;
  expected.resize(ours.size());
  for (std::size_t k = 0; k < ours.size(); ++k)
    std::memcpy(expected[k].histogram, ours[k].data(), sizeof(VfhSignature));
  const std::string theirs = ::testing::TempDir() + "kinsim_pcl_vfh.pcd";
  const std::string mine = ::testing::TempDir() + "kinsim_core_vfh.pcd";
  ASSERT_EQ(pcl::io::savePCDFileBinary(theirs, expected), 0);
  kinsim::core::write_vfh_pcd(mine, ours);
  auto slurp = [](const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  EXPECT_EQ(slurp(mine), slurp(theirs));
  std::remove(theirs.c_str());
  std::remove(mine.c_str());
}

}  // namespace
