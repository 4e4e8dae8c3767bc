/// `kinsim describe` as scripts use it: one-line errors with a non-zero exit and nothing
/// written, and on success the PCD savePCDFileBinary writes for PFH / FPFH / VFH signatures,
/// holding what compute_pfh / compute_fpfh / compute_vfh / compute_cvfh give.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstring>
#include <fstream>

#include "core/features/descriptors.hpp"
#include "core/features/vfh.hpp"
#include "core/io/pcd_cloud.hpp"
#include "tests/support/kinsim_process.hpp"

namespace {

using kinsim::testing::KinsimRun;

class DescribeCli : public kinsim::testing::ScratchDirTest {
 protected:
  KinsimRun run(const std::string& args) { return kinsim::testing::run_kinsim("describe " + args); }

  void expect_failure(const std::string& args, const std::string& part) {
    kinsim::testing::expect_one_line_error(run(args), args, part);
    EXPECT_FALSE(std::filesystem::exists(out())) << args;
  }

  std::string bun0() const { return std::string(KINSIM_TEST_DATA_DIR) + "/bun0.pcd"; }
  std::string out() const { return (dir_ / "out.pcd").string(); }
  std::string file(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
};

TEST_F(DescribeCli, RejectsBadInput) {
  const std::string ok = " --descriptor pfh --radius 0.01";
  expect_failure((dir_ / "missing.pcd").string() + " " + out() + ok, "missing.pcd");
  expect_failure(bun0() + " " + out() + " --descriptor pfh --radius 0", "--radius");
  expect_failure(bun0() + " " + out() + " --descriptor pfh --radius -1", "--radius");
  expect_failure(bun0() + " " + out() + " --descriptor shot --radius 0.01", "--descriptor");
  const std::string xyz = file("xyz.pcd",
                               "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                               "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
                               "0 0 1\n0.001 0 1\n");
  expect_failure(xyz + " " + out() + ok, "normal");
  expect_failure(bun0() + " " + out() + ok + " --indices " + file("far.txt", "0\n397\n"), "397");
  expect_failure(bun0() + " " + out() + ok + " --indices " + file("neg.txt", "-1\n"), "-1");
  expect_failure(bun0() + " " + out() + ok + " --indices " + file("junk.txt", "1\nabc\n"), "abc");
  expect_failure(bun0() + " " + out() + ok + " --indices " + (dir_ / "none.txt").string(),
                 "none.txt");
}

TEST_F(DescribeCli, WritesPclSignatureClouds) {
  const kinsim::core::PcdCloud bun = kinsim::core::read_pcd(bun0());
  const kinsim::core::BruteForceSearch search(bun.points);
  const kinsim::core::DescriptorInput in{bun.points, bun.normals, search};

  KinsimRun r = run(bun0() + " " + out() + " --descriptor pfh --radius 0.01 --threads 2 --indices " +
                 file("idx.txt", "0\n12\n 200 \n"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto pfh = kinsim::core::compute_pfh(in, {0, 12, 200}, 0.01f);
  const std::string pfh_header =
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS pfh\nSIZE 4\nTYPE F\n"
      "COUNT 125\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA binary\n";
  std::string bytes = kinsim::testing::slurp(out());
  ASSERT_EQ(bytes.size(), pfh_header.size() + 3 * 125 * 4);
  EXPECT_EQ(bytes.substr(0, pfh_header.size()), pfh_header);
  EXPECT_EQ(0, std::memcmp(bytes.data() + pfh_header.size(), pfh.data(), 3 * 125 * 4));

  /// Default queries: every valid point of the cloud.
  r = run(bun0() + " " + out() + " --descriptor fpfh --radius 0.01");
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<int> all(bun.points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  const auto fpfh = kinsim::core::compute_fpfh(in, all, 0.01f);
  const std::string fpfh_header =
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS fpfh\nSIZE 4\nTYPE F\n"
      "COUNT 33\nWIDTH 397\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 397\nDATA binary\n";
  bytes = kinsim::testing::slurp(out());
  ASSERT_EQ(bytes.size(), fpfh_header.size() + 397 * 33 * 4);
  EXPECT_EQ(bytes.substr(0, fpfh_header.size()), fpfh_header);
  EXPECT_EQ(0, std::memcmp(bytes.data() + fpfh_header.size(), fpfh.data(), 397 * 33 * 4));
}

TEST_F(DescribeCli, RejectsBadClusterInput) {
  expect_failure(bun0() + " " + out() + " --descriptor vfh --vfh-mode fixed", "--vfh-mode");
  expect_failure(bun0() + " " + out() + " --descriptor cvfh --radius -0.01", "--radius");
  expect_failure(bun0() + " " + out() + " --descriptor cvfh --cluster-tolerance 0",
                 "--cluster-tolerance");
  expect_failure(bun0() + " " + out() + " --descriptor vfh --indices " + file("one.txt", "3\n"),
                 "at least 2");
  expect_failure(
      bun0() + " " + out() + " --descriptor vfh --indices " + file("far.txt", "0\n400\n"), "400");
  /// Normals without curvature: VFH works, CVFH needs the curvature.
  const std::string no_curvature =
      file("nc.pcd",
           "VERSION 0.7\nFIELDS x y z normal_x normal_y normal_z\nSIZE 4 4 4 4 4 4\n"
           "TYPE F F F F F F\nCOUNT 1 1 1 1 1 1\nWIDTH 3\nHEIGHT 1\n"
           "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n0 0 1 0 0 -1\n0.01 0 1 0 0 -1\n"
           "nan nan nan nan nan nan\n");
  expect_failure(no_curvature + " " + out() + " --descriptor cvfh", "curvature");
  /// A cluster index on an invalid point.
  expect_failure(
      no_curvature + " " + out() + " --descriptor vfh --indices " + file("nan.txt", "0\n2\n"),
      "invalid");
  const KinsimRun r = run(no_curvature + " " + out() + " --descriptor vfh");
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST_F(DescribeCli, WritesVfhAndCvfhSignatureClouds) {
  const kinsim::core::PcdCloud bun = kinsim::core::read_pcd(bun0());
  std::vector<int> all(bun.points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  const std::string header =
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS vfh\nSIZE 4\nTYPE F\n"
      "COUNT 308\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA binary\n";

  for (const char* mode : {"pcl-compatible", "corrected"}) {
    const KinsimRun r = run(bun0() + " " + out() + " --descriptor vfh --vfh-mode " + mode);
    ASSERT_EQ(r.code, 0) << r.err;
    kinsim::core::VfhOptions options;
    options.mode = *kinsim::core::parse_vfh_mode(mode);
    const kinsim::core::VfhSignature vfh =
        kinsim::core::compute_vfh(bun.points, bun.normals, all, options);
    const std::string bytes = kinsim::testing::slurp(out());
    ASSERT_EQ(bytes.size(), header.size() + 308 * 4) << mode;
    EXPECT_EQ(bytes.substr(0, header.size()), header);
    EXPECT_EQ(0, std::memcmp(bytes.data() + header.size(), vfh.data(), 308 * 4)) << mode;
  }

  /// CVFH of a cluster given by indices, with PCL's milk-test settings.
  std::string idx;
  std::vector<int> cluster;
  for (int i = 0; i < 300; ++i) idx += std::to_string(i) + "\n", cluster.push_back(i);
  const KinsimRun r = run(bun0() + " " + out() +
                       " --descriptor cvfh --radius 0.02 --cluster-tolerance 0.015"
                       " --angle-threshold 0.13 --curvature-threshold 0.025 --min-points 20"
                       " --threads 2 --indices " +
                       file("cluster.txt", idx));
  ASSERT_EQ(r.code, 0) << r.err;
  kinsim::core::CvfhOptions options;
  options.normal_radius = 0.02f;
  options.cluster_tolerance = 0.015f;
  options.angle_threshold = 0.13f;
  options.curvature_threshold = 0.025f;
  options.min_points = 20;
  const auto cvfh =
      kinsim::core::compute_cvfh(bun.points, bun.normals, bun.curvature, cluster, options);
  ASSERT_FALSE(cvfh.signatures.empty());
  const std::string n = std::to_string(cvfh.signatures.size());
  const std::string cvfh_header =
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS vfh\nSIZE 4\nTYPE F\n"
      "COUNT 308\nWIDTH " +
      n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA binary\n";
  const std::string bytes = kinsim::testing::slurp(out());
  ASSERT_EQ(bytes.size(), cvfh_header.size() + cvfh.signatures.size() * 308 * 4);
  EXPECT_EQ(bytes.substr(0, cvfh_header.size()), cvfh_header);
  EXPECT_EQ(0, std::memcmp(bytes.data() + cvfh_header.size(), cvfh.signatures.data(),
                           cvfh.signatures.size() * 308 * 4));
}

}  // namespace
