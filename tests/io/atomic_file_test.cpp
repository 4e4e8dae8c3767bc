#include "common/atomic_file.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <sys/wait.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include "render/io/png_io.hpp"

namespace kinsim {
namespace {

namespace fs = std::filesystem;

/// A fresh folder per test, removed afterwards.
class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("kinsim_atomic_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  /// Names of everything in `folder` (not recursive).
  static std::vector<std::string> listing(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

TEST_F(AtomicFileTest, WritesContentAndCreatesFolders) {
  const fs::path target = dir_ / "a" / "b" / "file.bin";
  const std::string bytes("hello\0world", 11);
  write_file_atomic(target, bytes);
  EXPECT_EQ(slurp(target), bytes);
  EXPECT_EQ(listing(target.parent_path()), std::vector<std::string>{"file.bin"});
}

TEST_F(AtomicFileTest, ReplacesExistingFile) {
  const fs::path target = dir_ / "file.txt";
  write_file_atomic(target, "first version, longer");
  write_file_atomic(target, "second");
  EXPECT_EQ(slurp(target), "second");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"file.txt"});
}

TEST_F(AtomicFileTest, EmptyContent) {
  const fs::path target = dir_ / "empty";
  write_file_atomic(target, "");
  EXPECT_TRUE(fs::is_regular_file(target));
  EXPECT_EQ(fs::file_size(target), 0u);
}

TEST_F(AtomicFileTest, TemporaryNamesAreDistinctAndBesideTheTarget) {
  const fs::path target = dir_ / "x.pcd";
  AtomicWrite a(target), b(target);
  EXPECT_NE(a.temp_path(), b.temp_path());
  EXPECT_EQ(a.temp_path().parent_path(), target.parent_path());
  const std::string prefix =
      "x.pcd.tmp-" + atomic_file_detail::host_name() + "-" + std::to_string(::getpid()) + "-";
  EXPECT_EQ(a.temp_path().filename().string().rfind(prefix, 0), 0u) << a.temp_path();
  EXPECT_EQ(a.target(), target);
}

TEST_F(AtomicFileTest, StaleTemporariesOfDeadProcessesAreRemoved) {
  // A child that exits at once: its pid is then free, as a SIGKILLed writer's would be.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);
  const std::string host = atomic_file_detail::host_name();
  const fs::path sub = dir_ / "samples";
  fs::create_directories(sub);
  const fs::path dead = sub / ("a.pcd.tmp-" + host + "-" + std::to_string(child) + "-3");
  const fs::path live = dir_ / ("b.pcd.tmp-" + host + "-" + std::to_string(::getpid()) + "-0");
  const fs::path other = dir_ / ("c.pcd.tmp-elsewhere-" + std::to_string(child) + "-1");
  const fs::path user = dir_ / "notes.tmp-keep";
  for (const fs::path& p : {dead, live, other, user}) std::ofstream(p) << "x";
  EXPECT_EQ(remove_stale_temporaries(dir_), 1u);
  EXPECT_FALSE(fs::exists(dead));
  for (const fs::path& p : {live, other, user}) EXPECT_TRUE(fs::exists(p)) << p;
}

TEST_F(AtomicFileTest, InterruptRemovesTheTemporaryInFlight) {
  const fs::path target = dir_ / "big.pcd";
  const pid_t child = ::fork();
  if (child == 0) {
    remove_temporaries_on_interrupt();
    AtomicWrite w(target);
    std::ofstream(w.temp_path()) << "half";
    ::raise(SIGTERM);
    ::_exit(3);  // not reached
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  EXPECT_TRUE(fs::is_empty(dir_));
}

// Renaming a file over an existing folder fails (even for root), the same failure a full or
// read-only destination would give at the last step.
TEST_F(AtomicFileTest, FailedRenameLeavesTargetAndNoTemporary) {
  const fs::path target = dir_ / "occupied";
  fs::create_directories(target / "inside");
  try {
    write_file_atomic(target, "data");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(target / "inside"));
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"occupied"});
}

TEST_F(AtomicFileTest, UncommittedWriteIsDiscarded) {
  const fs::path target = dir_ / "keep.txt";
  write_file_atomic(target, "old");
  {
    AtomicWrite w(target);
    std::ofstream(w.temp_path()) << "half-written new content";
    EXPECT_TRUE(fs::exists(w.temp_path()));
  }
  EXPECT_EQ(slurp(target), "old");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"keep.txt"});
}

TEST_F(AtomicFileTest, WriterThatThrowsNeverTouchesTarget) {
  const fs::path target = dir_ / "keep.txt";
  write_file_atomic(target, "old");
  auto failing_writer = [&] {
    AtomicWrite w(target);
    std::ofstream out(w.temp_path());
    out << "partial";
    out.flush();
    throw std::runtime_error("encoder failed halfway");
    w.commit();  // never reached
  };
  EXPECT_THROW(failing_writer(), std::runtime_error);
  EXPECT_EQ(slurp(target), "old");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"keep.txt"});
}

TEST_F(AtomicFileTest, ParentIsAFile) {
  write_file_atomic(dir_ / "plain", "x");
  EXPECT_THROW(write_file_atomic(dir_ / "plain" / "child", "y"), std::runtime_error);
  EXPECT_EQ(slurp(dir_ / "plain"), "x");
}

TEST_F(AtomicFileTest, RealWriterFailsCleanly) {
  const fs::path target = dir_ / "picture.png";
  fs::create_directories(target);
  const std::uint8_t rgb[3] = {1, 2, 3};
  EXPECT_THROW(write_png_rgb8(target, 1, 1, rgb), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"picture.png"});
}

}  // namespace
}  // namespace kinsim
