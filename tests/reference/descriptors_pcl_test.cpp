/// PFH and FPFH against PCL's PFHEstimation and FPFHEstimation (kd-tree radius search, the same
/// points and normals) on the synthetic frame and on PCL's real table scene, and the pair
/// features against pcl::computePairFeatures, and the signature writers against
/// savePCDFileBinary. PCL's headers stay in this one translation unit.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>

#include <pcl/features/fpfh.h>
#include <pcl/features/pfh.h>
#include <pcl/features/pfh_tools.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "core/features/descriptors.hpp"
#include "core/io/pcd_cloud.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/search/organized_search.hpp"
#include "tests/core/synthetic_cloud.hpp"

namespace {

using kinsim::core::OrganizedCloud;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Frame {
  OrganizedCloud cloud;
  kinsim::core::NormalCloud normals;
  pcl::PointCloud<pcl::PointXYZ>::Ptr pcl_points;
  pcl::PointCloud<pcl::Normal>::Ptr pcl_normals;
};

/// The cloud with our exact normals at 3 cm, and both in PCL's types.
Frame make_frame(OrganizedCloud cloud) {
  Frame f;
  f.cloud = std::move(cloud);
  kinsim::core::NormalOptions options;
  options.radius = 0.03f;
  f.normals = kinsim::core::estimate_normals(f.cloud, options);
  f.pcl_points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  f.pcl_normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  f.pcl_points->resize(f.cloud.size());
  f.pcl_normals->resize(f.cloud.size());
  for (std::size_t i = 0; i < f.cloud.size(); ++i) {
    const Eigen::Vector3f& p = f.cloud.points[i];
    const Eigen::Vector3f& n = f.normals.normals[i];
    (*f.pcl_points)[i] = pcl::PointXYZ(p.x(), p.y(), p.z());
    (*f.pcl_normals)[i] = pcl::Normal(n.x(), n.y(), n.z());
    (*f.pcl_normals)[i].curvature = f.normals.curvature[i];
  }
  f.pcl_points->width = f.pcl_normals->width = f.cloud.width;
  f.pcl_points->height = f.pcl_normals->height = f.cloud.height;
  f.pcl_points->is_dense = f.pcl_normals->is_dense = false;
  return f;
}

/// A fixed set of valid query pixels.
std::vector<int> valid_queries(const OrganizedCloud& cloud, std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, int(cloud.size()) - 1);
  std::vector<int> indices;
  while (indices.size() < count) {
    const int i = pick(rng);
    if (cloud.valid(i)) indices.push_back(i);
  }
  return indices;
}

/// Largest |ours − PCL| over every bin; NaN histograms must be NaN in both.
template <typename Ours, typename Theirs>
double max_difference(const std::vector<Ours>& ours, const pcl::PointCloud<Theirs>& theirs,
                      std::size_t& nan_mismatch) {
  double worst = 0;
  nan_mismatch = 0;
  for (std::size_t k = 0; k < ours.size(); ++k)
    for (std::size_t b = 0; b < ours[k].size(); ++b) {
      const float a = ours[k][b], e = theirs[k].histogram[b];
      if (std::isnan(a) || std::isnan(e)) {
        nan_mismatch += std::isnan(a) != std::isnan(e);
        continue;
      }
      worst = std::max(worst, double(std::abs(a - e)));
    }
  return worst;
}

void compare_with_pcl(const Frame& f, const std::string& name) {
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(f.pcl_points);
  const kinsim::core::OrganizedWindowSearch search(f.cloud);
  const kinsim::core::DescriptorInput in{f.cloud.points, f.normals.normals, search};

  /// Pair features bit for bit over neighbouring pairs.
  {
    const std::vector<int> queries = valid_queries(f.cloud, 200, 7);
    std::size_t pairs = 0, exact = 0;
    std::vector<int> nb;
    std::vector<float> d2;
    for (const int q : queries) {
      search.radius_search(q, 0.03f, nb, d2);
      for (const int j : nb) {
        float a[4], e[4];
        const bool ok =
            kinsim::core::pair_features(f.cloud.points[q], f.normals.normals[q], f.cloud.points[j],
                                        f.normals.normals[j], a[0], a[1], a[2], a[3]);
        const bool pcl_ok = pcl::computePairFeatures(
            (*f.pcl_points)[q].getVector4fMap(), (*f.pcl_normals)[q].getNormalVector4fMap(),
            (*f.pcl_points)[j].getVector4fMap(), (*f.pcl_normals)[j].getNormalVector4fMap(), e[0],
            e[1], e[2], e[3]);
        ++pairs;
        bool same = ok == pcl_ok;
        for (int k = 0; k < 4; ++k)
          same = same && (a[k] == e[k] || (std::isnan(a[k]) && std::isnan(e[k])));
        exact += same;
      }
    }
    std::printf("%s pair features: %zu of %zu pairs bit-identical to PCL\n", name.c_str(), exact,
                pairs);
    EXPECT_EQ(exact, pairs) << name;
  }

  {
    const float r = 0.03f;
    const std::vector<int> queries = valid_queries(f.cloud, 64, 11);
    pcl::PFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::PFHSignature125> pfh;
    pfh.setInputCloud(f.pcl_points);
    pfh.setInputNormals(f.pcl_normals);
    pfh.setSearchMethod(tree);
    /// Our radius is a float; handing PCL the same value widened keeps r² bit-identical.
    pfh.setRadiusSearch(double(r));
    pfh.setIndices(std::make_shared<pcl::Indices>(queries.begin(), queries.end()));
    pcl::PointCloud<pcl::PFHSignature125> expected;
    auto t0 = Clock::now();
    pfh.compute(expected);
    const double pcl_s = seconds_since(t0);
    t0 = Clock::now();
    /// One thread, as PFHEstimation runs, so the printed times compare like with like.
    const auto ours = kinsim::core::compute_pfh(in, queries, r, /*threads=*/1);
    const double our_s = seconds_since(t0);
    ASSERT_EQ(expected.size(), ours.size());
    std::size_t nan_mismatch = 0;
    const double worst = max_difference(ours, expected, nan_mismatch);
    std::printf(
        "%s PFH r=3cm, %zu queries: max abs diff %.3g, NaN mismatches %zu (PCL %.2fs, "
        "ours %.2fs)\n",
        name.c_str(), queries.size(), worst, nan_mismatch, pcl_s, our_s);
    EXPECT_LE(worst, 1e-3) << name;
    EXPECT_EQ(nan_mismatch, 0u) << name;
  }

  {
    const float r = 0.02f;
    const std::vector<int> queries = valid_queries(f.cloud, 300, 13);
    pcl::FPFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> fpfh;
    fpfh.setInputCloud(f.pcl_points);
    fpfh.setInputNormals(f.pcl_normals);
    fpfh.setSearchMethod(tree);
    fpfh.setRadiusSearch(double(r));
    fpfh.setIndices(std::make_shared<pcl::Indices>(queries.begin(), queries.end()));
    pcl::PointCloud<pcl::FPFHSignature33> expected;
    auto t0 = Clock::now();
    fpfh.compute(expected);
    const double pcl_s = seconds_since(t0);
    t0 = Clock::now();
    const auto ours = kinsim::core::compute_fpfh(in, queries, r, /*threads=*/1);
    const double our_s = seconds_since(t0);
    ASSERT_EQ(expected.size(), ours.size());
    std::size_t nan_mismatch = 0;
    const double worst = max_difference(ours, expected, nan_mismatch);
    std::printf(
        "%s FPFH r=2cm, %zu queries: max abs diff %.3g, NaN mismatches %zu (PCL %.2fs, "
        "ours %.2fs)\n",
        name.c_str(), queries.size(), worst, nan_mismatch, pcl_s, our_s);
    EXPECT_LE(worst, 1e-3) << name;
    EXPECT_EQ(nan_mismatch, 0u) << name;
  }
}

TEST(DescriptorsPcl, SyntheticFrameMatchesPfhAndFpfhEstimation) {
  compare_with_pcl(make_frame(kinsim::testing::synthetic_frame()), "synthetic");
}

TEST(DescriptorsPcl, TableSceneMatchesPfhAndFpfhEstimation) {
  const auto pcd = kinsim::core::read_pcd(std::string(KINSIM_TEST_DATA_DIR) +
                                          "/table_scene_mug_stereo_textured.pcd");
  compare_with_pcl(make_frame(kinsim::core::to_organized_cloud(pcd)), "table_scene");
}

/// Our writer and savePCDFileBinary on the same signatures must give the same bytes.
template <typename Signature, typename PclSignature, typename Write>
void expect_same_file(const std::vector<Signature>& ours, Write write, const std::string& name) {
  pcl::PointCloud<PclSignature> expected;
  expected.resize(ours.size());
  for (std::size_t k = 0; k < ours.size(); ++k)
    std::memcpy(expected[k].histogram, ours[k].data(), sizeof(Signature));
  const std::string theirs = ::testing::TempDir() + "kinsim_pcl_" + name + ".pcd";
  const std::string mine = ::testing::TempDir() + "kinsim_core_" + name + ".pcd";
  ASSERT_EQ(pcl::io::savePCDFileBinary(theirs, expected), 0);
  write(mine, ours);
  auto slurp = [](const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  EXPECT_EQ(slurp(mine), slurp(theirs)) << name;
  std::remove(theirs.c_str());
  std::remove(mine.c_str());
}

TEST(DescriptorsPcl, WritersAreByteCompatibleWithSavePCDFileBinary) {
  std::vector<kinsim::core::PfhSignature> pfh(5);
  std::vector<kinsim::core::FpfhSignature> fpfh(7);
  float v = 0.0f;
  for (auto& s : pfh)
    for (float& x : s) x = (v += 0.37f);
  for (auto& s : fpfh)
    for (float& x : s) x = (v -= 0.91f);
  expect_same_file<kinsim::core::PfhSignature, pcl::PFHSignature125>(
      pfh, kinsim::core::write_pfh_pcd, "pfh");
  expect_same_file<kinsim::core::FpfhSignature, pcl::FPFHSignature33>(
      fpfh, kinsim::core::write_fpfh_pcd, "fpfh");
}

}  // namespace
