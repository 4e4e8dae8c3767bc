/// kinsim dataset end to end: files and labels, determinism over threads and shards, resuming,
/// --verify, and bad input that loses nothing.

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/support/kinsim_process.hpp"

namespace fs = std::filesystem;

namespace {

using kinsim::testing::folder_contents;
using kinsim::testing::run_kinsim;
using kinsim::testing::slurp;

/// 8 samples: a noisy chair and a clean table, 4 azimuths at 2 m, QVGA.
constexpr const char* kSpec =
    "description: test set\n"
    "seed: 3\n"
    "views: {azimuths_deg: [0, 90, 180, 270], distances: [2.0]}\n"
    "models:\n"
    "  - {generator: chair, first_seed: 1, split: test, noise: kinect-white}\n"
    "  - {generator: table, first_seed: 2, split: train}\n";

struct Point {
  float x, y, z;
  std::uint32_t rgba, label;
};

/// The records of one of our binary PCD files (header up to DATA binary).
std::vector<Point> read_pcd(const fs::path& file, std::size_t record, std::string* header) {
  const std::string bytes = slurp(file);
  const std::size_t data = bytes.find("DATA binary\n");
  EXPECT_NE(data, std::string::npos) << file;
  *header = bytes.substr(0, data);
  const std::size_t start = data + std::strlen("DATA binary\n");
  std::vector<Point> out((bytes.size() - start) / record);
  for (std::size_t i = 0; i < out.size(); ++i)
    std::memcpy(&out[i], bytes.data() + start + i * record, record);
  return out;
}

class DatasetCli : public kinsim::testing::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    spec_ = dir_ / "spec.yaml";
    std::ofstream(spec_) << kSpec;
  }
  kinsim::testing::KinsimRun generate(const fs::path& out, const std::string& extra = "") {
    return run_kinsim("dataset " + spec_.string() + " --out " + out.string() + " " + extra);
  }
  fs::path spec_;
};

TEST_F(DatasetCli, SamplesCarryFramesSegmentedObjectsAndLabels) {
  const fs::path out = dir_ / "set";
  const auto r = generate(out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("8 samples: 8 rendered, 0 already there"), std::string::npos) << r.out;
  const auto description = nlohmann::json::parse(slurp(out / "dataset.json"));
  EXPECT_EQ(description["num_samples"], 8);
  EXPECT_EQ(description["classes"][0]["name"], "chair");
  EXPECT_EQ(description["instances"][1]["key"], "table-2");

  std::ifstream manifest(out / "manifest.jsonl");
  std::string line;
  int n = 0;
  while (std::getline(manifest, line)) {
    const auto rec = nlohmann::json::parse(line);
    EXPECT_EQ(rec["index"], n);
    const std::string cls = n < 4 ? "chair" : "table";
    EXPECT_EQ(rec["class"], cls);
    EXPECT_EQ(rec["noise"], n < 4 ? "kinect-white" : "none");
    EXPECT_EQ(rec["view"]["distance"], 2.0);
    ASSERT_EQ(rec["files"].size(), 2u);
    std::string frame_header, object_header;
    const auto frame =
        read_pcd(out / rec["files"][0]["path"].get<std::string>(), 20, &frame_header);
    const auto object =
        read_pcd(out / rec["files"][1]["path"].get<std::string>(), 16, &object_header);
    EXPECT_NE(frame_header.find("WIDTH 320\nHEIGHT 240\n"), std::string::npos);
    EXPECT_NE(object_header.find("FIELDS x y z rgb\n"), std::string::npos);
    ASSERT_EQ(frame.size(), 320u * 240u);
    // The segmented cloud is exactly the frame's object-labelled points with depth, in order.
    std::vector<Point> want;
    std::size_t floor = 0;
    for (const Point& p : frame) {
      if (p.label == 1 && std::isfinite(p.z)) want.push_back(p);
      floor += p.label == 2;
    }
    EXPECT_GT(want.size(), 500u) << rec["key"];  // a chair or table at 2 m fills a good part
    EXPECT_GT(floor, 5000u);
    EXPECT_EQ(rec["object_points"], want.size());
    ASSERT_EQ(object.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
      ASSERT_EQ(object[i].x, want[i].x);
      ASSERT_EQ(object[i].z, want[i].z);
      // The camera stands 2 m from the object's axis, so its points lie about that far away.
      ASSERT_GT(want[i].z, 1.0f);
      ASSERT_LT(want[i].z, 3.0f);
    }
    ++n;
  }
  EXPECT_EQ(n, 8);
  const auto v = run_kinsim("dataset --verify " + out.string());
  EXPECT_EQ(v.code, 0) << v.err;
  EXPECT_NE(v.out.find("verified 8 samples, 16 files"), std::string::npos) << v.out;
}

TEST_F(DatasetCli, SameBytesForAnyThreadCountAndAnySharding) {
  ASSERT_EQ(generate(dir_ / "one", "--threads 1").code, 0);
  const auto reference = folder_contents(dir_ / "one");
  ASSERT_EQ(generate(dir_ / "two", "--threads 2").code, 0);
  EXPECT_TRUE(folder_contents(dir_ / "two") == reference);

  const fs::path sharded = dir_ / "sharded";
  for (int i : {2, 0, 1}) {
    const auto r = generate(sharded, "--shard " + std::to_string(i) + " --num-shards 3");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const auto unmerged = run_kinsim("dataset --verify " + sharded.string());
  EXPECT_NE(unmerged.code, 0);
  EXPECT_NE(unmerged.err.find("--merge"), std::string::npos) << unmerged.err;
  const auto m = run_kinsim("dataset --merge " + sharded.string());
  ASSERT_EQ(m.code, 0) << m.err;
  const auto merged = folder_contents(sharded);
  EXPECT_EQ(merged.size(), reference.size());
  EXPECT_TRUE(merged == reference);
}

TEST_F(DatasetCli, MergeWaitsForEveryShard) {
  const fs::path out = dir_ / "set";
  ASSERT_EQ(generate(out, "--shard 0 --num-shards 2").code, 0);
  const auto m = run_kinsim("dataset --merge " + out.string());
  EXPECT_NE(m.code, 0);
  EXPECT_NE(m.err.find("shard-0001-of-0002.jsonl: missing"), std::string::npos) << m.err;
  EXPECT_EQ(std::count(m.err.begin(), m.err.end(), '\n'), 1) << m.err;
}

TEST_F(DatasetCli, ResumeRendersOnlyWhatIsMissingAndEndsIdentical) {
  const fs::path out = dir_ / "set";
  ASSERT_EQ(generate(out).code, 0);
  const auto reference = folder_contents(out);

  // An interrupted run: no final manifest, a journal whose last line was cut, one sample file
  // never written and one half written.
  std::string journal;
  {
    std::ifstream in(out / "manifest.jsonl");
    std::string line;
    for (int i = 0; i < 5 && std::getline(in, line); ++i) journal += line + "\n";
  }
  journal += "{\"index\": 5, \"key\": \"tab";
  fs::remove(out / "manifest.jsonl");
  fs::create_directories(out / ".journal");
  std::ofstream(out / ".journal/shard-0000-of-0001.jsonl") << journal;
  fs::remove(out / "samples/chair-1/kinect-qvga/d2000_az090.pcd");
  fs::resize_file(out / "samples/chair-1/kinect-qvga/d2000_az180.object.pcd", 100);
  fs::remove(out / "samples/table-2/kinect-qvga/d2000_az270.pcd");

  const auto r = generate(out);
  ASSERT_EQ(r.code, 0) << r.err;
  // Samples 0, 3 and 4 are journalled and intact; 1 and 2 are damaged; 5-7 were never journalled.
  EXPECT_NE(r.out.find("8 samples: 5 rendered, 3 already there"), std::string::npos) << r.out;
  EXPECT_TRUE(folder_contents(out) == reference);

  const auto again = generate(out);
  EXPECT_NE(again.out.find("0 rendered, 8 already there"), std::string::npos) << again.out;
}

TEST_F(DatasetCli, VerifyNamesEveryBadFile) {
  const fs::path out = dir_ / "set";
  ASSERT_EQ(generate(out).code, 0);
  fs::remove(out / "samples/table-2/kinect-qvga/d2000_az000.object.pcd");
  {
    std::fstream f(out / "samples/chair-1/kinect-qvga/d2000_az090.pcd",
                   std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(400);
    f.put('\x7f');
  }
  const auto before = folder_contents(out);
  const auto v = run_kinsim("dataset --verify " + out.string());
  EXPECT_NE(v.code, 0);
  EXPECT_EQ(std::count(v.err.begin(), v.err.end(), '\n'), 3) << v.err;  // two files + summary
  EXPECT_NE(v.err.find("d2000_az000.object.pcd: missing"), std::string::npos) << v.err;
  EXPECT_NE(v.err.find("d2000_az090.pcd: corrupted (SHA-256 differs"), std::string::npos) << v.err;
  EXPECT_TRUE(folder_contents(out) == before);  // verifying changes nothing
}

TEST_F(DatasetCli, BadInputFailsInOneLineAndLosesNothing) {
  auto expect_failure = [&](const std::string& args, const std::string& want) {
    const auto r = run_kinsim(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(want), std::string::npos) << args << "\n-> " << r.err;
  };
  auto spec = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  };
  const fs::path never = dir_ / "never";
  expect_failure(
      "dataset " + spec("a.yaml", "models:\n  - {generator: sofa}\n") + " --out " + never.string(),
      "a.yaml:2: unknown class 'sofa'");
  expect_failure("dataset " + spec("b.yaml", "models:\n  - {mesh: gone.glb, class: crate}\n") +
                     " --out " + never.string(),
                 "gone.glb");
  expect_failure("dataset " +
                     spec("c.yaml", "views: {distances: []}\nmodels: [{generator: chair}]\n") +
                     " --out " + never.string(),
                 "c.yaml:1: views.distances is empty");
  EXPECT_FALSE(fs::exists(never));
  std::ofstream(dir_ / "a-file") << "x";
  expect_failure("dataset " + spec_.string() + " --out " + (dir_ / "a-file/set").string(),
                 "cannot create the output folder");

  // A folder holding another dataset is left alone.
  const fs::path out = dir_ / "set";
  ASSERT_EQ(generate(out).code, 0);
  const auto before = folder_contents(out);
  expect_failure(
      "dataset " + spec("d.yaml", std::string(kSpec) + "floor: false\n") + " --out " + out.string(),
      "holds another dataset");
  EXPECT_TRUE(folder_contents(out) == before);
  expect_failure("dataset --verify " + (dir_ / "nothing").string(), "dataset.json: missing");
  expect_failure(
      "dataset " + spec_.string() + " --out " + out.string() + " --shard 3 --num-shards 2",
      "--shard must be in 0..1");
}

}  // namespace
