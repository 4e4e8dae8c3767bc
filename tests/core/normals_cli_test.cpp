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
#include "tests/support/scratch_dir.hpp"

namespace {

struct Result {
  int code = -1;
  std::string err;
};

class NormalsCli : public kinsim::testing::ScratchDirTest {
 protected:
  Result run(const std::string& args) {
    const std::string err = (dir_ / "stderr.txt").string();
    const std::string cmd = std::string(KINSIM_BINARY) + " normals " + args + " 2>" + err;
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
    const Result r =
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
  const Result r = run(data("bun0.pcd") + " " + out() + " --radius 0.01");
  ASSERT_EQ(r.code, 0) << r.err;
  const kinsim::core::PcdCloud c = kinsim::core::read_pcd(out());
  EXPECT_EQ(c.width, 397);
  EXPECT_EQ(c.height, 1);
}

}  // namespace
