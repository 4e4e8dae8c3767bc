/// Bad input as a user meets it: the malformed files and option values that once hung, aborted,
/// crashed or exhausted kinsim, each run as a process under a 1 GB address-space limit and a
/// 20 s timeout. Each must end with exit 1 (bad input) or 2 (bad usage) and one line on stderr.

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/kinsim_process.hpp"

namespace kinsim {
namespace {

namespace fs = std::filesystem;
using testing::KinsimRun;

const fs::path kCorpus = fs::path(KINSIM_SOURCE_DIR) / "tests/fuzz/corpus";

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;  // ASan reserves terabytes of address space: no ulimit -v
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

/// `kinsim ARGS` in a shell that limits it to 1 GB of address space and 20 s.
KinsimRun run_limited(const std::string& args) {
  const std::string limit = kSanitized ? "" : "ulimit -v 1048576; ";
  const std::string cmd = "bash -c '" + limit + "exec timeout -s KILL 20 " +
                          std::string(KINSIM_BINARY) + " " + args + "'";
  KinsimRun r;
  const fs::path err = fs::temp_directory_path() / ("kinsim_limited_" + std::to_string(::getpid()));
  FILE* pipe = ::popen((cmd + " 2>" + err.string()).c_str(), "r");
  char buf[4096];
  while (std::fread(buf, 1, sizeof buf, pipe) > 0) {
  }
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = testing::slurp(err);
  fs::remove(err);
  return r;
}

class ReliabilityCli : public testing::ScratchDirTest {
 protected:
  /// The corpus file `name` without its first byte (the fuzz targets' format selector), as
  /// `file` with the extension a user's file would have.
  fs::path unprefixed(const std::string& corpus_name, const std::string& file) {
    std::ifstream in(kCorpus / corpus_name, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir_ / file, std::ios::binary) << bytes.substr(1);
    return dir_ / file;
  }

  void expect(const std::string& args, int code, const std::string& part) {
    SCOPED_TRACE(args);
    const KinsimRun r = run_limited(args);
    EXPECT_EQ(r.code, code) << r.err;  // 137 would be the timeout's SIGKILL, -1 a signal
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  }
};

TEST_F(ReliabilityCli, MalformedMeshesEndInOneLine) {
  const std::string out = (dir_ / "out.ply").string();
  expect("convert " + unprefixed("mesh/ply_header_early.ply.seed", "a.ply").string() + " " + out, 1,
         "file ends inside the PLY header");
  expect("convert " + unprefixed("mesh/ply_bin_cut.ply.seed", "b.ply").string() + " " + out, 1,
         "file ends inside the PLY header");
  expect("convert " + unprefixed("mesh/ply_faces_short.ply.seed", "c.ply").string() + " " + out, 1,
         "more than the file's 180 bytes can hold");
  expect("convert " + unprefixed("mesh/ply_huge.ply.seed", "d.ply").string() + " " + out, 1,
         "1000000000000 'vertex'");
  expect("convert " + unprefixed("mesh/bad_index.off.seed", "e.off").string() + " " + out, 1,
         "vertex index out of range");
  // Found by fuzzing: assimp reads an OFF file without its "OFF" line too, and reserved the
  // 3.4e15 vertices its counts declared.
  expect("convert " + unprefixed("mesh/off_headerless_huge.off.seed", "f.off").string() + " " + out,
         1, "header declares 3444444444444444 vertices");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ReliabilityCli, NonRegularFilesAreRefused) {
  const fs::path fifo = dir_ / "fifo.pcd", mesh_fifo = dir_ / "fifo.ply";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo(mesh_fifo.c_str(), 0600), 0);
  const std::string out = " " + (dir_ / "n.pcd").string() + " --radius 0.03";
  expect("normals /dev/zero" + out, 1, "/dev/zero: not a regular file");
  expect("normals /dev/urandom" + out, 1, "not a regular file");
  expect("normals " + fifo.string() + out, 1, "not a regular file");
  expect("normals " + dir_.string() + out, 1, "is a directory");
  expect("render " + fifo.string() + " --out " + (dir_ / "r").string(), 1, "not a regular file");
  expect("convert " + mesh_fifo.string() + " " + (dir_ / "x.ply").string(), 1,
         "not a regular file");
}

TEST_F(ReliabilityCli, MalformedCloudsAndModelsEndInOneLine) {
  const std::string pcd = (kCorpus / "pcd").string();
  expect("normals " + pcd + "/huge.pcd " + (dir_ / "n.pcd").string() + " --radius 0.03", 1,
         "more than the file's 157 bytes can hold");
  expect("normals " + pcd + "/ascii_abc.pcd " + (dir_ / "n.pcd").string() + " --radius 0.03", 1,
         "line 13: bad value 'abc'");
  const std::string cloud = pcd + "/organized_binary.pcd";
  expect("classify " + (kCorpus / "model_file/sizes_wrap.vfh").string() + " " + cloud, 1,
         "model truncated or padded");
  expect("classify " + (kCorpus / "model_file/cut_in_svm.vfh").string() + " " + cloud, 1,
         "model truncated or padded");
}

TEST_F(ReliabilityCli, ScenesThatWouldAbortEmbreeAreErrors) {
  const std::string out = " --out " + (dir_ / "r").string() + " --frames 1";
  const std::string scene = (kCorpus / "scene").string();
  expect("render " + scene + "/scale_tiny.yaml" + out, 1, ".scale must be in 1e-6..1e6");
  expect("render " + scene + "/cam_far.yaml" + out, 1, "must lie within 10000 m of the origin");
  expect("render " + scene + "/dupkey.yaml" + out, 1, "key 'seed' given twice");
  expect("render " + scene + "/twodoc.yaml" + out, 1, "a second YAML document");
  expect("render " + scene + "/complexkey.yaml" + out, 1, "a key must be a plain name");
  expect("render " + scene + "/mw1.yaml" + out, 1, "matching_width must be in 16..4096");
  EXPECT_FALSE(fs::exists(dir_ / "r" / "frames.json"));
}

TEST_F(ReliabilityCli, OptionValuesOutsideTheirRangeAreUsageErrors) {
  const std::string in = (kCorpus / "pcd/normals_unorganized.pcd").string();
  const std::string out = " " + (dir_ / "d.pcd").string();
  expect("describe " + in + out + " --descriptor cvfh --min-points 0", 2,
         "--min-points: 0 is outside 1..1000000000");
  expect("describe " + in + out + " --descriptor fpfh --radius inf", 2,
         "--radius: inf is outside 0.0001..0.5");
  expect("describe " + in + out + " --descriptor fpfh --radius 1e308", 2, "is outside");
  expect("describe " + in + out + " --descriptor fpfh --radius 5", 2, "is outside");
  expect("describe " + in + out + " --descriptor cvfh --curvature-threshold nan", 2,
         "nan is outside");
  expect("normals " + in + out + " --radius abc", 2, "'abc' is not a number");
  expect("render --frames 0 --out " + (dir_ / "r").string(), 2, "--frames: 0 is outside");
  expect("render --bogus --out " + (dir_ / "r").string(), 2, "--bogus");
}

TEST_F(ReliabilityCli, DatasetNamesNeverLeaveTheFolder) {
  const std::string out = " --out " + (dir_ / "ds").string();
  const std::string spec = (kCorpus / "dataset_spec").string();
  expect("dataset " + spec + "/name_dotdot.yaml" + out, 1, "name must be a plain file name");
  expect("dataset " + spec + "/name_long.yaml" + out, 1, "at most 100 characters");
  expect("dataset " + spec + "/scale_huge.yaml" + out, 1, ".scale must be in 1e-6..1e6");
  EXPECT_FALSE(fs::exists(dir_ / "ds"));
}

}  // namespace
}  // namespace kinsim
