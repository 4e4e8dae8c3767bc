/// `kinsim dataset --format bop`: the BOP layout's files and ids, its annotations against its
/// own images, sharding, resuming and --verify; and the pieces (PLY, diameter, JSON text).

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "dataset/bop_layout.hpp"
#include "dataset/bop_model.hpp"
#include "dataset/bop_sample.hpp"
#include "dataset/bop_scene_files.hpp"
#include "dataset/object_silhouette.hpp"
#include "render/io/png_io.hpp"
#include "tests/support/kinsim_process.hpp"

namespace fs = std::filesystem;

namespace {

using kinsim::testing::folder_contents;
using kinsim::testing::run_kinsim;
using kinsim::testing::slurp;
using nlohmann::json;

/// 9 samples: a chair, a table and a mug, 3 azimuths at 1.5 m, QVGA, noise-free.
constexpr const char* kSpec =
    "description: bop test set\n"
    "seed: 4\n"
    "views: {azimuths_deg: [0, 120, 240], distances: [1.5]}\n"
    "models:\n"
    "  - {generator: chair, first_seed: 1, split: test}\n"
    "  - {generator: table, first_seed: 2}\n"
    "  - {generator: mug, first_seed: 3, split: test}\n";

class BopLayout : public kinsim::testing::ScratchDirTest {
 protected:
  void SetUp() override {
    ScratchDirTest::SetUp();
    spec_ = dir_ / "spec.yaml";
    std::ofstream(spec_) << kSpec;
  }
  kinsim::testing::KinsimRun generate(const fs::path& out, const std::string& extra = "") {
    return run_kinsim("dataset " + spec_.string() + " --out " + out.string() + " --format bop " +
                      extra);
  }
  fs::path spec_;
};

json read_json(const fs::path& file) {
  return json::parse(slurp(file));
}

/// [x, y, w, h] of the non-zero samples of a one-channel PNG, -1s when there are none.
json png_box(const kinsim::PngImage& image) {
  std::vector<std::uint8_t> mask(image.samples.size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = image.samples[i] != 0;
  const kinsim::bop::PixelBox b = kinsim::bop::mask_box(mask, image.width, image.height);
  return {b.x, b.y, b.w, b.h};
}

TEST_F(BopLayout, ScenesHoldEveryViewWithAnnotationsMatchingTheImages) {
  const fs::path out = dir_ / "set";
  const auto r = generate(out);
  ASSERT_EQ(r.code, 0) << r.err;
  // The chair (instance 1, split test) is scene 1 with obj 1; the table, without a split, is
  // scene 2 of train with obj 2; the mug scene 3 of test.
  for (const auto& [folder, obj_id] : std::vector<std::pair<std::string, int>>{
           {"test/000001", 1}, {"train/000002", 2}, {"test/000003", 3}}) {
    const json camera = read_json(out / folder / "scene_camera.json");
    const json gt = read_json(out / folder / "scene_gt.json");
    const json info = read_json(out / folder / "scene_gt_info.json");
    ASSERT_EQ(gt.size(), 3u) << folder;
    for (int im = 0; im < 3; ++im) {
      const std::string key = std::to_string(im);
      const std::string stem = out.string() + "/" + folder + "/";
      const std::string image = kinsim::bop::six_digits(static_cast<std::uint32_t>(im));
      EXPECT_EQ(camera[key]["cam_K"], json({290.0, 0.0, 159.5, 0.0, 290.0, 119.5, 0.0, 0.0, 1.0}));
      EXPECT_EQ(camera[key]["depth_scale"], 0.1);
      EXPECT_EQ(gt[key][0]["obj_id"], obj_id);
      // The object stands at the world's origin: its pose in the camera is the world's.
      EXPECT_EQ(gt[key][0]["cam_R_m2c"], camera[key]["cam_R_w2c"]);
      const double distance = std::hypot(gt[key][0]["cam_t_m2c"][0].get<double>(),
                                         gt[key][0]["cam_t_m2c"][1].get<double>(),
                                         gt[key][0]["cam_t_m2c"][2].get<double>());
      EXPECT_GT(distance, 1400.0);  // mm: 1.5 m along the floor, 1 m up
      EXPECT_LT(distance, 1900.0);
      const auto rgb = kinsim::read_png(stem + "rgb/" + image + ".png");
      EXPECT_EQ(rgb.channels, 3);
      EXPECT_EQ(rgb.bit_depth, 8);
      const auto depth = kinsim::read_png(stem + "depth/" + image + ".png");
      EXPECT_EQ(depth.bit_depth, 16);
      const auto all = kinsim::read_png(stem + "mask/" + image + "_000000.png");
      const auto visib = kinsim::read_png(stem + "mask_visib/" + image + "_000000.png");
      ASSERT_EQ(all.width, 320);
      ASSERT_EQ(all.bit_depth, 8);
      std::size_t n_all = 0, n_visib = 0, n_valid = 0;
      for (std::size_t i = 0; i < all.samples.size(); ++i) {
        ASSERT_TRUE(all.samples[i] == 0 || all.samples[i] == 255);
        ASSERT_TRUE(visib.samples[i] == 0 || visib.samples[i] == all.samples[i]);
        n_all += all.samples[i] != 0;
        n_visib += visib.samples[i] != 0;
        n_valid += all.samples[i] && depth.samples[i] > 0;
      }
      const json& e = info[key][0];
      EXPECT_GT(n_all, 100u);
      EXPECT_EQ(e["px_count_all"], n_all);
      EXPECT_EQ(e["px_count_visib"], n_visib);
      EXPECT_EQ(e["px_count_valid"], n_valid);
      EXPECT_DOUBLE_EQ(e["visib_fract"].get<double>(),
                       static_cast<double>(n_visib) / static_cast<double>(n_all));
      EXPECT_EQ(e["bbox_visib"], png_box(visib));
      EXPECT_EQ(e["bbox_obj"], png_box(all));  // nothing runs off the image at 1.5 m
    }
  }
  const json models = read_json(out / "models/models_info.json");
  ASSERT_EQ(models.size(), 3u);
  for (const char* id : {"1", "2", "3"}) {
    EXPECT_GT(models[id]["diameter"].get<double>(), models[id]["size_z"].get<double>());
    EXPECT_GT(models[id]["size_z"].get<double>(), 50.0) << id;       // mm, not metres
    EXPECT_NEAR(models[id]["min_z"].get<double>(), 0.0, 1.0) << id;  // it stands on z = 0
  }
  EXPECT_TRUE(fs::exists(out / "models/obj_000001.ply"));
  EXPECT_EQ(read_json(out / "camera.json")["fx"], 290.0);
  EXPECT_FALSE(fs::exists(out / "samples"));
  const auto v = run_kinsim("dataset --verify " + out.string());
  EXPECT_EQ(v.code, 0) << v.err;
  // 4 images a sample, 3 models; camera.json, models_info.json, 3 files a scene.
  EXPECT_NE(v.out.find("verified 9 samples, 50 files"), std::string::npos) << v.out;
}

TEST_F(BopLayout, TheObjectBoxCoversWhatRunsOffTheImage) {
  std::ofstream(dir_ / "near.yaml") << "views: {azimuths_deg: [0], distances: [0.7]}\n"
                                       "models: [{generator: table, first_seed: 2}]\n";
  const fs::path out = dir_ / "near";
  const auto r = run_kinsim("dataset " + (dir_ / "near.yaml").string() + " --out " + out.string() +
                            " --format bop");
  ASSERT_EQ(r.code, 0) << r.err;
  const json e = read_json(out / "train/000001/scene_gt_info.json")["0"][0];
  const auto mask = kinsim::read_png(out / "train/000001/mask/000000_000000.png");
  const json in_image = png_box(mask);
  // As bop_toolkit counts it, px_count_all is the whole silhouette's, off the image too.
  const auto in_image_pixels = static_cast<std::size_t>(
      std::count_if(mask.samples.begin(), mask.samples.end(), [](auto v) { return v != 0; }));
  EXPECT_GT(e["px_count_all"].get<std::size_t>(), in_image_pixels);
  EXPECT_EQ(e["px_count_visib"], in_image_pixels);  // nothing in front of it
  EXPECT_DOUBLE_EQ(e["visib_fract"].get<double>(),
                   static_cast<double>(in_image_pixels) / e["px_count_all"].get<double>());
  const json& whole = e["bbox_obj"];
  EXPECT_TRUE(whole[0] < 0 || whole[1] < 0 || whole[0].get<int>() + whole[2].get<int>() > 320 ||
              whole[1].get<int>() + whole[3].get<int>() > 240)
      << whole;
  EXPECT_LE(whole[0], in_image[0]);
  EXPECT_LE(whole[1], in_image[1]);
  EXPECT_GE(whole[0].get<int>() + whole[2].get<int>(),
            in_image[0].get<int>() + in_image[2].get<int>());
  EXPECT_GE(whole[1].get<int>() + whole[3].get<int>(),
            in_image[1].get<int>() + in_image[3].get<int>());
  EXPECT_EQ(e["bbox_visib"], in_image);
}

TEST_F(BopLayout, TwoShardsMergedEqualOneRun) {
  ASSERT_EQ(generate(dir_ / "one").code, 0);
  const auto reference = folder_contents(dir_ / "one");
  const fs::path sharded = dir_ / "sharded";
  for (int i : {1, 0}) {
    const auto r = generate(sharded, "--shard " + std::to_string(i) + " --num-shards 2");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  // The shards split the table's scene (samples 0-3 and 4-8): its files wait for the merge.
  EXPECT_TRUE(fs::exists(sharded / "train/000002/rgb/000000.png"));
  EXPECT_TRUE(fs::exists(sharded / "train/000002/rgb/000001.png"));
  EXPECT_FALSE(fs::exists(sharded / "train/000002/scene_gt.json"));
  const auto m = run_kinsim("dataset --merge " + sharded.string());
  ASSERT_EQ(m.code, 0) << m.err;
  const auto merged = folder_contents(sharded);
  EXPECT_EQ(merged.size(), reference.size());
  EXPECT_TRUE(merged == reference);
}

TEST_F(BopLayout, ResumeKeepsWhatIsIntactAndRepairsTheRest) {
  const fs::path out = dir_ / "set";
  ASSERT_EQ(generate(out).code, 0);
  const auto reference = folder_contents(out);
  const fs::path kept = out / "train/000002/rgb/000001.png";
  const auto kept_time = fs::last_write_time(kept);
  const auto scene_time = fs::last_write_time(out / "train/000002/scene_gt.json");
  fs::remove(out / "test/000001/mask/000002_000000.png");
  fs::resize_file(out / "test/000001/scene_gt_info.json", 10);

  const auto r = generate(out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("9 samples: 1 rendered, 8 already there"), std::string::npos) << r.out;
  EXPECT_TRUE(folder_contents(out) == reference);
  EXPECT_EQ(fs::last_write_time(kept), kept_time);
  EXPECT_EQ(fs::last_write_time(out / "train/000002/scene_gt.json"), scene_time);
}

TEST_F(BopLayout, VerifyFlagsAFlippedByteInAnyFile) {
  const fs::path out = dir_ / "set";
  ASSERT_EQ(generate(out).code, 0);
  auto flip = [&](const std::string& file, std::streamoff at) {
    std::fstream f(out / file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(at);
    const char c = static_cast<char>(f.get());
    f.seekp(at);
    f.put(static_cast<char>(c ^ 0x01));
  };
  flip("test/000001/mask_visib/000001_000000.png", 60);
  flip("train/000002/scene_gt.json", 30);
  flip("models/obj_000002.ply", 400);
  const auto before = folder_contents(out);
  const auto v = run_kinsim("dataset --verify " + out.string());
  EXPECT_NE(v.code, 0);
  EXPECT_EQ(std::count(v.err.begin(), v.err.end(), '\n'), 4) << v.err;  // three files + summary
  for (const char* file :
       {"mask_visib/000001_000000.png", "000002/scene_gt.json", "models/obj_000002.ply"})
    EXPECT_NE(v.err.find(std::string(file) + ": corrupted (SHA-256 differs"), std::string::npos)
        << file << "\n"
        << v.err;
  EXPECT_TRUE(folder_contents(out) == before);
}

TEST_F(BopLayout, BadInputFailsInOneLine) {
  auto expect_failure = [&](const std::string& args, const std::string& want, int code) {
    const auto r = run_kinsim(args);
    EXPECT_EQ(r.code, code) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(want), std::string::npos) << args << "\n-> " << r.err;
  };
  const fs::path never = dir_ / "never";
  expect_failure("dataset " + spec_.string() + " --out " + never.string() + " --format coco",
                 "--format", 2);
  std::ofstream(dir_ / "bad-split.yaml") << "models:\n  - {generator: chair}\n"
                                            "  - {generator: mug, split: models}\n";
  expect_failure("dataset " + (dir_ / "bad-split.yaml").string() + " --out " + never.string() +
                     " --format bop",
                 "bad-split.yaml:3: split 'models' cannot be a BOP split folder", 1);
  EXPECT_FALSE(fs::exists(never));
  ASSERT_EQ(generate(dir_ / "set").code, 0);
  expect_failure("dataset --verify " + (dir_ / "set").string() + " --format bop",
                 "--format goes with SPEC.yaml --out DIR", 1);
  // A BOP folder is another dataset than the kinsim layout of the same spec.
  expect_failure("dataset " + spec_.string() + " --out " + (dir_ / "set").string(),
                 "holds another dataset", 1);
}

TEST(BopPieces, DiameterIsTheLargestVertexDistance) {
  std::mt19937 rng(7);
  std::normal_distribution<float> n(0.0f, 100.0f);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Eigen::Vector3f> v(300);
    for (auto& p : v) p = {n(rng), 0.3f * n(rng), 2.0f * n(rng)};
    double brute = 0;
    for (const auto& a : v)
      for (const auto& b : v) brute = std::max(brute, (a.cast<double>() - b.cast<double>()).norm());
    EXPECT_DOUBLE_EQ(kinsim::bop::vertex_diameter(v), brute);
  }
  EXPECT_EQ(kinsim::bop::vertex_diameter({}), 0.0);
}

TEST(BopPieces, JsonTextAsBopToolkitWritesIt) {
  const std::map<std::uint32_t, json> entries = {
      {10, json::array({{{"obj_id", 3}, {"cam_t_m2c", {1.5, -2, 3}}}})}, {2, json{{"b", 1}}}};
  EXPECT_EQ(kinsim::bop::bop_json_text(entries),
            "{\n  \"2\": {\"b\": 1},\n  \"10\": [{\"cam_t_m2c\": [1.5, -2, 3], \"obj_id\": 3}]\n}");
}

TEST(BopPieces, DepthValuesInTenthsOfAMillimetre) {
  EXPECT_EQ(kinsim::bop::depth_value(1.23456f), 12346);
  EXPECT_EQ(kinsim::bop::depth_value(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(kinsim::bop::depth_value(6.5f), 65000);
  EXPECT_EQ(kinsim::bop::depth_value(7.0f), 0);  // past what 16 bits hold: no return
}

TEST(BopPieces, PlyCarriesNormalsAndColoursInMillimetres) {
  kinsim::bop::BopModel m;
  m.vertices = {{0, 0, 0}, {1000, 0, 0}, {0, 1000, 0}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.colors = {{{1, 2, 3}}, {{4, 5, 6}}, {{7, 8, 9}}};
  m.triangles = {{0, 1, 2}};
  const std::string ply = kinsim::bop::model_ply_bytes(m, "test");
  const std::size_t body = ply.find("end_header\n") + 11;
  EXPECT_NE(ply.find("property float nx\n"), std::string::npos);
  EXPECT_NE(ply.find("property list uchar int vertex_indices\n"), std::string::npos);
  EXPECT_EQ(ply.size() - body, 3u * 27u + 13u);
  const json info = kinsim::bop::model_info(m);
  EXPECT_DOUBLE_EQ(info["diameter"].get<double>(), std::sqrt(2.0) * 1000.0);
  EXPECT_EQ(info["size_x"], 1000.0);
  EXPECT_EQ(info["min_z"], 0.0);
}

}  // namespace
