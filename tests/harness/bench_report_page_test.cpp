/// bench all's report.html opens from file:// in headless Chromium: no console message, every
/// suite and plot of bench.json on the page, not a blank screenshot. The input is a quick run's
/// bench.json and plots (bench-quick/), so the test takes seconds, not the suites' minute.

#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "harness/bench/bench_suite.hpp"
#include "tests/support/headless_chromium.hpp"
#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

using kinsim::testing::occurrences;

class BenchReportPage : public kinsim::testing::ScratchDirTest {};

TEST_F(BenchReportPage, RendersInChromiumWithEverySuiteAndPlot) {
  const fs::path fixture = fs::path(KINSIM_SOURCE_DIR) / "tests/harness/bench-quick";
  const fs::path out = dir_ / "bench";
  fs::create_directories(out);
  for (const auto& e : fs::directory_iterator(fixture))
    fs::copy_file(e.path(), out / e.path().filename());
  const nlohmann::json bench = nlohmann::json::parse(kinsim::testing::slurp(out / "bench.json"));
  kinsim::harness::write_bench_report(out, bench);
  const std::string html = kinsim::testing::slurp(out / "report.html");
  EXPECT_EQ(occurrences(html, "<svg"), 2u);
  EXPECT_EQ(occurrences(html, "<script"), 0u);
  EXPECT_EQ(occurrences(html, "<link"), 0u) << "one file: styles inline";

  if (kinsim::testing::chromium_binary().empty()) GTEST_SKIP() << "no chromium on PATH";
  const auto shown = kinsim::testing::show_in_chromium(fs::absolute(out / "report.html"), dir_);
  ASSERT_EQ(shown.code, 0);
  for (const std::string& line : shown.console) ADD_FAILURE() << "console: " << line;
  std::size_t suites = 0;
  for (const kinsim::harness::BenchSuite& s : kinsim::harness::bench_suites())
    if (bench.contains(s.name)) {
      ++suites;
      EXPECT_NE(shown.dom.find("<h2>" + s.name + ": "), std::string::npos) << s.name;
    }
  EXPECT_EQ(occurrences(shown.dom, "<h2>"), suites);
  EXPECT_EQ(occurrences(shown.dom, "<svg"), 2u);
  EXPECT_NE(shown.dom.find("<h3>Machine</h3>"), std::string::npos);
  EXPECT_GT(kinsim::testing::distinct_colours(shown.screenshot), 20u) << "a blank page";
}

}  // namespace
