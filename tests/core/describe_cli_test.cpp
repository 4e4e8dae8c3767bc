/// `kinsim describe` as scripts use it: one-line errors with a non-zero exit and nothing
/// written, and on success the PCD savePCDFileBinary writes for PFH / FPFH signatures, holding
/// what compute_pfh / compute_fpfh give.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstring>
#include <fstream>

#include "core/features/descriptors.hpp"
#include "core/io/pcd_cloud.hpp"
#include "tests/support/scratch_dir.hpp"

namespace {

struct Result {
  int code = -1;
  std::string err;
};

class DescribeCli : public kinsim::testing::ScratchDirTest {
 protected:
  Result run(const std::string& args) {
    const std::string err = (dir_ / "stderr.txt").string();
    const std::string cmd = std::string(KINSIM_BINARY) + " describe " + args + " 2>" + err;
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = kinsim::testing::slurp(err);
    return r;
  }

  void expect_failure(const std::string& args, const std::string& part) {
    const Result r = run(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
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
  expect_failure(bun0() + " " + out() + " --descriptor vfh --radius 0.01", "--descriptor");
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

  Result r = run(bun0() + " " + out() + " --descriptor pfh --radius 0.01 --threads 2 --indices " +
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

}  // namespace
