/// The kinsim command as scripts use it: exit codes, one-line errors, files on disk.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/support/kinsim_process.hpp"
#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

using kinsim::testing::slurp;
using Result = kinsim::testing::KinsimRun;

Result kinsim(const std::string& args) { return kinsim::testing::run_kinsim(args); }

class Cli : public kinsim::testing::ScratchDirTest {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

  /// Expects a failing run with one line on stderr containing each of `parts`, and no output.
  void expect_clean_failure(const std::string& args, const std::vector<std::string>& parts) {
    const fs::path out = dir_ / "never";
    const Result r = kinsim(args + " --out " + out.string());
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const auto& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "output written for: " << args;
  }
};

TEST_F(Cli, VersionAndHelp) {
  const Result v = kinsim("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.out.rfind("kinsim ", 0), 0u) << v.out;
  const Result h = kinsim("--help");
  EXPECT_EQ(h.code, 0);
  for (const char* sub : {"render", "convert", "bench", "demo"})
    EXPECT_NE(h.out.find(sub), std::string::npos) << sub;
  const Result rh = kinsim("render --help");
  EXPECT_EQ(rh.code, 0);
  EXPECT_NE(rh.out.find("--threads"), std::string::npos);
  EXPECT_NE(rh.out.find("none, kinect, kinect-fast or kinect-white"), std::string::npos) << rh.out;  // every model
  EXPECT_NE(kinsim("no-such-command").code, 0);
  EXPECT_NE(kinsim("").code, 0);
}

TEST_F(Cli, BadScenesFailWithOneLineNamingFileAndLine) {
  const fs::path unknown = write(
      "unknown.yaml",
      "frames: 2\nobjects:\n  - {name: a, shape: {type: sphere, radius: 1}, colour: [1, 2, 3]}\n");
  expect_clean_failure("render " + unknown.string(), {"unknown.yaml:3:", "unknown key 'colour'"});
  const fs::path malformed = write("malformed.yaml", "frames: [1, 2\nseed: {\n");
  expect_clean_failure("render " + malformed.string(), {"malformed.yaml:", "malformed YAML"});
  const fs::path zero = write("zero.yaml", "sensor: {width: 0, height: 480}\n");
  expect_clean_failure("render " + zero.string(), {"zero.yaml:1:", "sensor.width"});
  const fs::path negative =
      write("negative.yaml", "objects:\n  - {name: b, shape: {type: box, size: [1, -1, 1]}}\n");
  expect_clean_failure("render " + negative.string(), {"negative.yaml:2:", "size must be > 0"});
  const fs::path type = write("type.yaml", "frames: {a: 1}\n");
  expect_clean_failure("render " + type.string(), {"type.yaml:1:", "frames must be an integer"});
  expect_clean_failure("render " + (dir_ / "missing.yaml").string(),
                       {"missing.yaml", "cannot open"});
  expect_clean_failure("render --sensor kinect-v9", {"--sensor", "kinect-v9"});
  expect_clean_failure("render --frames 0", {"--frames"});
}

TEST_F(Cli, BadMeshesFailWithOneLineNamingSceneLineAndMesh) {
  const std::string broken = "/usr/share/assimp/models/invalid/empty.obj";
  ASSERT_TRUE(fs::exists(broken));
  const fs::path scene =
      write("broken.yaml",
            "objects:\n  - {name: ok, shape: {type: sphere, radius: 1}}\n  - {name: bad, mesh: " +
                broken + "}\n");
  expect_clean_failure("render " + scene.string(), {"broken.yaml:3:", "empty.obj"});
  const fs::path missing =
      write("missing_mesh.yaml", "objects:\n  - {name: m, mesh: nowhere.glb}\n");
  expect_clean_failure("render " + missing.string(), {"missing_mesh.yaml:2:", "nowhere.glb"});
  // A glTF binary cut in half.
  const std::string glb = slurp(fs::path(KINSIM_SOURCE_DIR) / "meshes/assets/textured_crate.gltf");
  write("cut.gltf", glb.substr(0, glb.size() / 2));
  const fs::path cut = write("cut.yaml", "objects:\n  - {name: m, mesh: cut.gltf}\n");
  expect_clean_failure("render " + cut.string(), {"cut.yaml:2:", "cut.gltf"});
}

/// Every file under `root`, relative path -> bytes.
std::map<std::string, std::string> tree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = slurp(e.path());
  return files;
}

TEST_F(Cli, ProgressIntoAFileIsPlainLines) {
  // stderr is a file here, as in a Slurm log: progress comes as whole lines, never redrawn.
  const Result r = kinsim("render --frames 30 --no-preview --out " + (dir_ / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  if (!r.err.empty()) {
    EXPECT_EQ(r.err.back(), '\n') << r.err;
    EXPECT_NE(r.err.find("render 30/30 frames"), std::string::npos) << r.err;
  }
}

TEST_F(Cli, OutputIsByteIdenticalForAnyThreadCount) {
  const fs::path a = dir_ / "a", b = dir_ / "b";
  ASSERT_EQ(kinsim("render --sensor kinect-qvga --frames 4 --threads 1 --out " + a.string()).code,
            0);
  ASSERT_EQ(kinsim("render --sensor kinect-qvga --frames 4 --threads 2 --out " + b.string()).code,
            0);
  auto ta = tree(a), tb = tree(b);
  ASSERT_EQ(ta.size(), tb.size());
  for (const auto& [path, bytes] : ta) {
    if (path == "manifest.json") continue;  // records the command line, which differs
    ASSERT_TRUE(tb.count(path)) << path;
    EXPECT_TRUE(bytes == tb[path]) << path << " differs between 1 and 2 threads";
  }
  auto ma = nlohmann::json::parse(ta["manifest.json"]),
       mb = nlohmann::json::parse(tb["manifest.json"]);
  EXPECT_EQ(ma["files"], mb["files"]);
  EXPECT_EQ(ma["frames"], mb["frames"]);
}

TEST_F(Cli, RenderWritesEveryOutputWithItsHashInTheManifest) {
  const fs::path out = dir_ / "r";
  const Result r = kinsim("render --sensor kinect-qvga --frames 2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f :
       {"cloud/000000.pcd", "cloud/000001.pcd", "depth/000001.png", "depth_exr/000001.exr",
        "gt_depth/000001.exr", "rgb/000001.png", "labels/class/000001.png",
        "labels/instance/000001.png", "motion/000001.png", "preview/000001.png", "manifest.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto m = nlohmann::json::parse(slurp(out / "manifest.json"));
  EXPECT_EQ(m["sensor"]["width"], 320);
  EXPECT_EQ(m["frames"].size(), 2u);
  EXPECT_EQ(m["classes"].size(), 5u);
  EXPECT_EQ(m["seed"], 7);
  EXPECT_NE(m["command_line"].get<std::string>().find("render"), std::string::npos);
  // No temporary left behind by the atomic writes.
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  std::size_t listed = 0;
  for (const auto& f : m["files"]) {
    ASSERT_TRUE(fs::exists(out / f["path"].get<std::string>()));
    EXPECT_EQ(f["sha256"].get<std::string>().size(), 64u);
    ++listed;
  }
  EXPECT_EQ(listed, 2u * 9u);
  // The PCD header is PCL's: organized 320 x 240, binary.
  const std::string pcd = slurp(out / "cloud/000001.pcd");
  EXPECT_NE(pcd.find("FIELDS x y z rgba label\n"),
            std::string::npos);  // as PCL writes PointXYZRGBL
  EXPECT_NE(pcd.find("WIDTH 320\nHEIGHT 240\n"), std::string::npos);
  EXPECT_NE(pcd.find("DATA binary\n"), std::string::npos);
}

TEST_F(Cli, TumLayout) {
  const fs::path out = dir_ / "tum";
  ASSERT_EQ(
      kinsim("render --layout tum --sensor kinect-qvga --frames 3 --out " + out.string()).code, 0);
  for (const char* f :
       {"rgb.txt", "depth.txt", "groundtruth.txt", "rgb/0.000000.png", "depth/0.066667.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::istringstream gt(slurp(out / "groundtruth.txt"));
  std::string line;
  int poses = 0;
  while (std::getline(gt, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double v[8];
    for (double& x : v) ASSERT_TRUE(fields >> x) << line;
    EXPECT_NEAR(v[3], 1.0, 1e-6);  // the default camera stands 1 m above the floor
    EXPECT_NEAR(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7], 1.0, 1e-5);
    ++poses;
  }
  EXPECT_EQ(poses, 3);
}

TEST_F(Cli, ConvertMeshToCloud) {
  const std::string obj = "/usr/share/assimp/models/OBJ/box.obj";
  const fs::path pcd = dir_ / "box.pcd", ply = dir_ / "box.ply", sampled = dir_ / "s.pcd";
  EXPECT_EQ(kinsim("convert " + obj + " " + pcd.string()).code, 0);
  EXPECT_EQ(kinsim("convert " + obj + " " + ply.string()).code, 0);
  EXPECT_NE(slurp(pcd).find("FIELDS x y z"), std::string::npos);
  EXPECT_EQ(slurp(ply).rfind("ply\n", 0), 0u);
  ASSERT_EQ(kinsim("convert --sample 500 " + obj + " " + sampled.string()).code, 0);
  EXPECT_NE(slurp(sampled).find("POINTS 500\n"), std::string::npos);
  const Result bad =
      kinsim("convert /usr/share/assimp/models/invalid/empty.obj " + (dir_ / "x.pcd").string());
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("empty.obj"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "x.pcd"));
}

}  // namespace
