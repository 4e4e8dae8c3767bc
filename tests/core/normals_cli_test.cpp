/// `kinsim normals` as scripts use it: one-line errors with a non-zero exit, and a PointNormal
/// PCD with the input's shape on success.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>

#include "core/io/pcd_cloud.hpp"
#include "tests/support/kinsim_process.hpp"

namespace {

using kinsim::testing::KinsimRun;

class NormalsCli : public kinsim::testing::ScratchDirTest {
 protected:
  KinsimRun run(const std::string& args) { return kinsim::testing::run_kinsim("normals " + args); }

  void expect_failure(const std::string& args, const std::string& part) {
    kinsim::testing::expect_one_line_error(run(args), args, part);
  }

  std::string data(const std::string& name) const {
    return std::string(KINSIM_TEST_DATA_DIR) + "/" + name;
  }
  std::string out() const { return (dir_ / "out.pcd").string(); }
};

TEST_F(NormalsCli, RejectsBadInput) {
  expect_failure((dir_ / "missing.pcd").string() + " " + out() + " --radius 0.02", "missing.pcd");
  expect_failure(data("office1.pcd") + " " + out() + " --radius 0", "--radius");
  expect_failure(data("office1.pcd") + " " + out() + " --radius -0.1", "--radius");
  expect_failure(data("office1.pcd") + " " + out() + " --radius 0.02 --method slow", "--method");
  expect_failure(data("bun0.pcd") + " " + out() + " --radius 0.02 --method fast", "organized");
  std::ofstream(dir_ / "junk.pcd") << "not a pcd\n";
  expect_failure((dir_ / "junk.pcd").string() + " " + out() + " --radius 0.02", "junk.pcd");
  EXPECT_FALSE(std::filesystem::exists(out()));
}

TEST_F(NormalsCli, WritesOrganizedPointNormals) {
  for (const char* method : {"exact", "fast"}) {
    const KinsimRun r =
        run(data("office1.pcd") + " " + out() + " --radius 0.02 --threads 2 --method " + method);
    ASSERT_EQ(r.code, 0) << r.err;
    const kinsim::core::PcdCloud c = kinsim::core::read_pcd(out());
    EXPECT_EQ(c.width, 640);
    EXPECT_EQ(c.height, 480);
    ASSERT_EQ(c.normals.size(), c.points.size());
    const std::size_t finite = std::count_if(
        c.normals.begin(), c.normals.end(), [](const Eigen::Vector3f& n) { return n.allFinite(); });
    EXPECT_GT(finite, 150000u) << method;
  }
}

TEST_F(NormalsCli, ExactOnUnorganizedCloudUsesBruteForce) {
  const KinsimRun r = run(data("bun0.pcd") + " " + out() + " --radius 0.01");
  ASSERT_EQ(r.code, 0) << r.err;
  const kinsim::core::PcdCloud c = kinsim::core::read_pcd(out());
  EXPECT_EQ(c.width, 397);
  EXPECT_EQ(c.height, 1);
}

}  // namespace
