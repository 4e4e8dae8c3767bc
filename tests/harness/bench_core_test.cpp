/// `kinsim bench core` on tiny configurations: the JSON's shape and the agreement figures
/// that show both sides computed the same thing (timings are not checked: they belong to
/// benchmarks, not tests), the plot, and clean failures.

#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/support/kinsim_process.hpp"
#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

using Result = kinsim::testing::KinsimRun;

class BenchCore : public kinsim::testing::ScratchDirTest {
 protected:
  Result run(const std::string& args) { return kinsim::testing::run_kinsim("bench core " + args); }
};

void expect_timing_row(const nlohmann::json& row) {
  for (const char* key : {"kinsim_ms", "pcl_ms", "ratio"}) {
    ASSERT_TRUE(row.contains(key)) << row.dump();
    EXPECT_GT(row[key].get<double>(), 0.0) << key;
  }
  EXPECT_NEAR(row["ratio"].get<double>(),
              row["pcl_ms"].get<double>() / row["kinsim_ms"].get<double>(), 1e-9);
  EXPECT_EQ(row["kinsim_runs"], 1);
  EXPECT_EQ(row["pcl_runs"], 1);
  EXPECT_TRUE(row["baseline"].is_string());
}

TEST_F(BenchCore, QuickRunWritesEverySection) {
  const fs::path json = dir_ / "core.json";
  const Result r =
      run("--sensor kinect-qvga --radii 0.01 --repeat 1 --pcl-repeat 1 --json " + json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* section : {"normals-exact", "normals-fast", "pfh", "fpfh"})
    EXPECT_NE(r.out.find(section), std::string::npos) << r.out;

  const nlohmann::json j = nlohmann::json::parse(kinsim::testing::slurp(json));
  ASSERT_TRUE(j.contains("core"));
  ASSERT_EQ(j["core"].size(), 1u);
  const nlohmann::json& q = j["core"]["kinect-qvga"];
  EXPECT_EQ(q["input"]["width"], 320);
  EXPECT_EQ(q["input"]["height"], 240);
  EXPECT_GT(q["input"]["valid_points"].get<int>(), 10000);
  EXPECT_GE(q["threads"].get<int>(), 1);
  EXPECT_EQ(q["load"], 0);

  ASSERT_EQ(q["normals_exact"].size(), 1u);
  const nlohmann::json& exact = q["normals_exact"][0];
  expect_timing_row(exact);
  EXPECT_FLOAT_EQ(exact["radius"].get<float>(), 0.01f);
  EXPECT_GT(exact["kinsim_1thread_ms"].get<double>(), 0.0);
  EXPECT_GE(exact["agreement"]["within_1e-4"].get<double>(), 0.999);
  EXPECT_EQ(exact["agreement"]["nan_mismatches"], 0);

  ASSERT_EQ(q["normals_fast"].size(), 1u);
  const nlohmann::json& fast = q["normals_fast"][0];
  expect_timing_row({{"kinsim_ms", fast["kinsim_ms"]},
                     {"pcl_ms", fast["pcl_ms"]},
                     {"ratio", fast["ratio"]},
                     {"kinsim_runs", 1},
                     {"pcl_runs", 1},
                     {"baseline", fast["baseline"]}});
  EXPECT_TRUE(fast["radius"].is_null());
  ASSERT_EQ(fast["angular_error_vs_exact_deg"].size(), 1u);
  const nlohmann::json& error = fast["angular_error_vs_exact_deg"][0];
  EXPECT_GE(error["p95"].get<double>(), error["median"].get<double>());
  EXPECT_TRUE(fast.contains("target"));

  for (const char* key : {"pfh", "fpfh"}) {
    ASSERT_EQ(q[key].size(), 1u) << key;
    const nlohmann::json& row = q[key][0];
    expect_timing_row(row);
    EXPECT_LE(row["agreement"]["max_bin_diff"].get<double>(), 1e-3) << key;
    EXPECT_GT(row["agreement"]["compared"].get<int>(), 0) << key;
  }
  EXPECT_EQ(q["pfh"][0]["points"], 64);
}

TEST_F(BenchCore, RealFrameBinnedToQvgaAndPlotted) {
  const fs::path json = dir_ / "core.json";
  const std::string cloud =
      std::string(KINSIM_TEST_DATA_DIR) + "/table_scene_mug_stereo_textured.pcd";
  const Result r =
      run("--sensor kinect-qvga --sections normals-exact --radii 0.01,0.015 "
          "--repeat 1 --cloud " +
          cloud + " --json " + json.string() + " --plots " + (dir_ / "plots").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(kinsim::testing::slurp(json));
  const nlohmann::json& q = j["core"]["kinect-qvga"];
  EXPECT_EQ(q["input"]["width"], 320);
  EXPECT_NE(q["input"]["source"].get<std::string>().find("binned"), std::string::npos);
  EXPECT_FALSE(q.contains("pfh"));
  ASSERT_EQ(q["normals_exact"].size(), 2u);
  const std::string svg = kinsim::testing::slurp(dir_ / "plots" / "bench-core-kinect-qvga.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("PCL normals-exact"), std::string::npos);
}

TEST_F(BenchCore, LoadIsRunAndRecorded) {
  const fs::path json = dir_ / "core.json";
  const Result r =
      run("--sensor kinect-qvga --sections normals-exact --radii 0.01 --repeat 1 "
          "--threads 2 --load 2 --json " +
          json.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("load 2"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(kinsim::testing::slurp(json));
  const nlohmann::json& q = j["core"]["kinect-qvga"];
  EXPECT_EQ(q["load"], 2);
  EXPECT_EQ(q["threads"], 2);
  ASSERT_EQ(q["normals_exact"].size(), 1u);
  expect_timing_row(q["normals_exact"][0]);
  EXPECT_GE(q["normals_exact"][0]["agreement"]["within_1e-4"].get<double>(), 0.999);
}

TEST_F(BenchCore, BadInputFailsWithOneLine) {
  for (const std::string args :
       {"--cloud /nonexistent/frame.pcd", "--sections bogus", "--radii -0.01", "--load -1"}) {
    const Result r = run("--sensor kinect-qvga --repeat 1 " + args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
  const Result r = run("--sensor kinect-qvga --repeat 1 --cloud /nonexistent/frame.pcd");
  EXPECT_NE(r.err.find("/nonexistent/frame.pcd"), std::string::npos) << r.err;
}

}  // namespace
