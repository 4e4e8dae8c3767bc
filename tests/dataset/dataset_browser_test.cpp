/// kinsim dataset --browse: the page opens from file:// in headless Chromium with no console
/// message, one entry per sample and its thumbnails drawn, in either layout; a link to a sample
/// shows its manifest entry; strings from the dataset stay text; a folder that is not a dataset
/// is refused in one line.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "tests/support/headless_chromium.hpp"
#include "tests/support/kinsim_process.hpp"

namespace fs = std::filesystem;

namespace {

using kinsim::testing::occurrences;
using kinsim::testing::run_kinsim;
using kinsim::testing::slurp;

/// 4 samples: a clean chair (train) and a noisy table (test), 2 azimuths at 2 m, QVGA; the
/// description would end the page's data early and run a script if it were not escaped.
constexpr const char* kSpec =
    "description: 'browse </script><script>throw new Error(\"not escaped\")</script> & <b>'\n"
    "seed: 3\n"
    "views: {azimuths_deg: [0, 90], distances: [2.0]}\n"
    "models:\n"
    "  - {generator: chair, first_seed: 1, split: train}\n"
    "  - {generator: table, first_seed: 2, split: test, noise: kinect-white}\n";

class DatasetBrowser : public kinsim::testing::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    spec_ = dir_ / "spec.yaml";
    std::ofstream(spec_) << kSpec;
  }
  fs::path spec_;
};

/// The text of the page's metadata panel.
std::string details(const std::string& dom) {
  const std::size_t start = dom.find("<pre id=\"details\">");
  const std::size_t end = dom.find("</pre>", start);
  return start == std::string::npos || end == std::string::npos ? ""
                                                                : dom.substr(start, end - start);
}

TEST_F(DatasetBrowser, PageShowsEverySampleInChromium) {
  const fs::path set = dir_ / "set";
  auto r = run_kinsim("dataset " + spec_.string() + " --out " + set.string() + " --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_kinsim("dataset --browse " + set.string() + " --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("index.html: 4 samples"), std::string::npos) << r.out;
  for (const char* what : {"depth", "labels", "rgb"})
    EXPECT_TRUE(fs::exists(
        set / ("browse/samples/chair-1/kinect-qvga/d2000_az090." + std::string(what) + ".png")))
        << what;
  const std::string html = slurp(set / "index.html");
  EXPECT_EQ(occurrences(html, "</script>"), 2u);  // the data's and the program's, no other
  EXPECT_EQ(html.find("http"), std::string::npos) << "the page must not reach the network";

  if (kinsim::testing::chromium_binary().empty()) GTEST_SKIP() << "no chromium on PATH";
  const auto shown = kinsim::testing::show_in_chromium(fs::absolute(set / "index.html"), dir_);
  ASSERT_EQ(shown.code, 0);
  for (const std::string& line : shown.console) ADD_FAILURE() << "console: " << line;
  EXPECT_EQ(occurrences(shown.dom, "class=\"sample\""), 4u) << shown.dom.substr(0, 2000);
  EXPECT_EQ(occurrences(shown.dom, "<img "), 12u);
  EXPECT_NE(shown.dom.find("4 of 4 samples"), std::string::npos);
  EXPECT_NE(shown.dom.find("&lt;/script&gt;&lt;script&gt;throw"), std::string::npos)
      << "the description shows as text";
  EXPECT_GT(kinsim::testing::distinct_colours(shown.screenshot), 100u) << "a blank page";
}

TEST_F(DatasetBrowser, AFolderThatIsNotADatasetIsRefusedInOneLine) {
  const auto r = run_kinsim("dataset --browse " + dir_.string());
  kinsim::testing::expect_one_line_error(r, "--browse", "not a kinsim dataset");
  EXPECT_FALSE(fs::exists(dir_ / "index.html"));
}

TEST_F(DatasetBrowser, ALinkToASampleShowsItsManifestEntry) {
  const fs::path set = dir_ / "set";
  ASSERT_EQ(run_kinsim("dataset " + spec_.string() + " --out " + set.string()).code, 0);
  ASSERT_EQ(run_kinsim("dataset --browse " + set.string()).code, 0);
  if (kinsim::testing::chromium_binary().empty()) GTEST_SKIP() << "no chromium on PATH";
  const auto shown = kinsim::testing::show_in_chromium(fs::absolute(set / "index.html"), dir_,
                                                       "table-2%2Fkinect-qvga%2Fd2000_az090");
  ASSERT_EQ(shown.code, 0);
  for (const std::string& line : shown.console) ADD_FAILURE() << "console: " << line;
  const std::string panel = details(shown.dom);
  EXPECT_NE(panel.find("\"key\": \"table-2/kinect-qvga/d2000_az090\""), std::string::npos) << panel;
  EXPECT_NE(panel.find("samples/table-2/kinect-qvga/d2000_az090.object.pcd"), std::string::npos);
  EXPECT_EQ(occurrences(shown.dom, "class=\"sample selected\""), 1u);
}

TEST_F(DatasetBrowser, ASampleWhoseFrameIsGoneIsNamedAndShownWithoutPictures) {
  const fs::path set = dir_ / "set";
  ASSERT_EQ(run_kinsim("dataset " + spec_.string() + " --out " + set.string()).code, 0);
  fs::remove(set / "samples/chair-1/kinect-qvga/d2000_az000.pcd");
  const auto r = run_kinsim("dataset --browse " + set.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("warning: chair-1/kinect-qvga/d2000_az000: no pictures"), std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("4 samples, 1 without pictures"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(set / "browse/samples/chair-1/kinect-qvga/d2000_az000.depth.png"));
}

TEST_F(DatasetBrowser, ABopLayoutFolderShowsItsOwnImages) {
  const fs::path set = dir_ / "bop";
  auto r = run_kinsim("dataset " + spec_.string() + " --out " + set.string() +
                      " --format bop --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_kinsim("dataset --browse " + set.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(set / "browse/train/000001/depth/000001.depth.png"));
  const std::string html = slurp(set / "index.html");
  EXPECT_NE(html.find("\"path\":\"train/000001/rgb/000001.png\""), std::string::npos);
  EXPECT_NE(html.find("\"path\":\"test/000002/mask_visib/000000_000000.png\""), std::string::npos);

  if (kinsim::testing::chromium_binary().empty()) GTEST_SKIP() << "no chromium on PATH";
  const auto shown = kinsim::testing::show_in_chromium(fs::absolute(set / "index.html"), dir_);
  ASSERT_EQ(shown.code, 0);
  for (const std::string& line : shown.console) ADD_FAILURE() << "console: " << line;
  EXPECT_EQ(occurrences(shown.dom, "class=\"sample\""), 4u);
  EXPECT_EQ(occurrences(shown.dom, "<img "), 12u);
  EXPECT_GT(kinsim::testing::distinct_colours(shown.screenshot), 100u) << "a blank page";
}

}  // namespace
