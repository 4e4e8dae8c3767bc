/// `kinsim bench all --quick`: bench.json holds every suite and the machine, and the reports
/// exist with their plots (timings are not checked: they belong to benchmarks, not tests).

#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/support/headless_chromium.hpp"
#include "tests/support/kinsim_process.hpp"
#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

using kinsim::testing::slurp;

class BenchAll : public kinsim::testing::ScratchDirTest {};

TEST_F(BenchAll, QuickRunWritesBenchJsonAndReports) {
  const fs::path out = dir_ / "bench";
  const auto r = kinsim::testing::run_kinsim("bench all --quick --threads 2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(out / "bench.json"));
  EXPECT_TRUE(j["quick"].get<bool>());
  for (const char* key : {"cpu", "cores", "memory_gib", "os", "compiler", "build_type", "simd",
                          "kinsim_version", "git_commit", "date"})
    EXPECT_TRUE(j["machine"].contains(key)) << key;
  EXPECT_EQ(j["machine"]["threads_used"], 2);
  EXPECT_GT(j["machine"]["cores"].get<int>(), 0);
  for (const char* suite : {"render", "core", "motion"}) {
    ASSERT_TRUE(j.contains(suite)) << suite;
    for (const char* sensor : {"kinect-vga", "kinect-qvga"})
      EXPECT_TRUE(j[suite].contains(sensor)) << suite << " " << sensor;
  }
  EXPECT_GT(j["render"]["kinect-qvga"]["fps"].get<double>(), 0.0);
  EXPECT_EQ(j["core"]["kinect-vga"]["normals_exact"].size(), 2u);  // two radii: a curve
  EXPECT_GT(j["motion"]["kinect-qvga"]["ms_per_frame"].get<double>(), 0.0);

  const std::string html = slurp(out / "report.html");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("PCL normals-exact"), std::string::npos);
  EXPECT_NE(html.find("Machine"), std::string::npos);
  const std::string md = slurp(out / "report.md");
  for (const char* svg : {"bench-core-kinect-vga.svg", "bench-core-kinect-qvga.svg"}) {
    EXPECT_NE(md.find(std::string("](") + svg + ")"), std::string::npos) << svg;
    EXPECT_TRUE(fs::exists(out / svg)) << svg;
  }
  // This run's own report, as a reader opens it (bench_report_page_test.cpp checks it in depth).
  if (kinsim::testing::chromium_binary().empty()) return;
  const auto shown = kinsim::testing::show_in_chromium(fs::absolute(out / "report.html"), dir_);
  EXPECT_EQ(shown.code, 0);
  for (const std::string& line : shown.console) ADD_FAILURE() << "console: " << line;
  EXPECT_GT(kinsim::testing::distinct_colours(shown.screenshot), 20u) << "a blank page";
}

}  // namespace
