/// Progress lines: redrawn on a terminal; into a log, a plain line every 10 s and one summary,
/// never a `\r`; nothing at all for a run under a second.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "harness/progress.hpp"

namespace {

using kinsim::harness::Progress;

/// A stream whose text the test reads back, and a clock the test moves.
class ProgressTest : public ::testing::Test {
 protected:
  void SetUp() override { stream_ = std::tmpfile(); }
  void TearDown() override { std::fclose(stream_); }

  std::string text() const {
    std::fflush(stream_);
    std::rewind(stream_);
    std::string s;
    for (int c; (c = std::fgetc(stream_)) != EOF;) s += static_cast<char>(c);
    return s;
  }
  static long count(const std::string& s, char c) { return std::count(s.begin(), s.end(), c); }

  std::FILE* stream_ = nullptr;
  double now_ = 0.0;
};

TEST_F(ProgressTest, QuickRunsStayQuiet) {
  {
    Progress p("render", 100, "frames", stream_, false, [this] { return now_; });
    now_ = 0.5;
    p.step(100);
  }
  EXPECT_EQ(text(), "");
}

TEST_F(ProgressTest, IntoALogOneLineEveryTenSecondsAndASummary) {
  {
    Progress p("render", 100, "frames", stream_, false, [this] { return now_; });
    // 1000 updates over 40 s: a redrawn line would have written each of them.
    for (int k = 1; k <= 1000; ++k) {
      now_ = k / 25.0;
      p.step(k / 10);
    }
    p.finish();
  }
  const std::string s = text();
  EXPECT_EQ(count(s, '\r'), 0) << s;
  EXPECT_EQ(count(s, '\n'), 5) << s;  // at 10, 20, 30 and 40 s, then the summary
  EXPECT_NE(s.find("render 25/100 frames"), std::string::npos) << s;
  EXPECT_NE(s.find("render 100/100 frames  2.5 frames/s  in 40.0 s\n"), std::string::npos) << s;
}

TEST_F(ProgressTest, OnATerminalOneLineRedrawn) {
  {
    Progress p("render", 100, "frames", stream_, true, [this] { return now_; });
    for (int k = 1; k <= 100; ++k) {
      now_ = 0.05 * k;
      p.step(k);
    }
  }  // the destructor writes the summary
  const std::string s = text();
  EXPECT_EQ(count(s, '\n'), 1) << s;
  EXPECT_EQ(s.back(), '\n');
  EXPECT_GT(count(s, '\r'), 10) << s;
  EXPECT_NE(s.find("render 100/100 frames"), std::string::npos) << s;
}

}  // namespace
