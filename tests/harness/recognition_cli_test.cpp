/// `kinsim train`, `classify` and `recognize` as scripts use them: a small dataset spec trained
/// into one model file, an object view classified and its nearest training views found, and
/// bad input refused with one line.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/kinsim_process.hpp"
#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Result = kinsim::testing::KinsimRun;

Result kinsim(const std::string& args) {
  return kinsim::testing::run_kinsim(args);
}

/// Two classes, two instances each, four noise-free views at 1 m: 16 object views.
constexpr const char* kSpec =
    "description: recognition CLI test\n"
    "seed: 3\n"
    "sensors: [kinect-qvga]\n"
    "views: {azimuths_deg: [0, 90, 180, 270], distances: [1.0]}\n"
    "models:\n"
    "  - {generator: chair, count: 2, first_seed: 0, split: train}\n"
    "  - {generator: table, count: 2, first_seed: 0, split: train}\n";

class RecognitionCli : public kinsim::testing::ScratchDirTest {
 protected:
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

  void expect_one_line_failure(const Result& r, const std::string& part) {
    EXPECT_NE(r.code, 0);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  }
};

TEST_F(RecognitionCli, TrainClassifyRecognize) {
  const fs::path spec = write("spec.yaml", kSpec);
  const fs::path model = dir_ / "model.vfh";
  const Result t = kinsim("train " + spec.string() + " --out " + model.string() + " --threads 2");
  ASSERT_EQ(t.code, 0) << t.err;
  const json summary = json::parse(t.out);
  EXPECT_EQ(summary.at("classes"), json({"chair", "table"}));
  EXPECT_EQ(summary.at("views").get<int>(), 16);
  EXPECT_EQ(summary.at("novelty").at("quantile").get<double>(), 0.99);
  EXPECT_GT(summary.at("novelty").at("limit").get<double>(), 0.0);
  EXPECT_EQ(summary.at("novelty").at("held_out").get<int>(), 16);
  ASSERT_TRUE(fs::is_regular_file(model));
  for (const auto& e : fs::directory_iterator(dir_))  // written by rename: no temporary left
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  std::ifstream header(model);
  std::string first;
  std::getline(header, first);
  EXPECT_EQ(first, "kinsim-vfh-model 1");

  // One training view's object cloud, from the dataset the model was trained on.
  const fs::path data = dir_ / "model.vfh.dataset";
  std::ifstream manifest(data / "manifest.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(manifest, line));
  const json record = json::parse(line);
  fs::path cloud;
  for (const json& f : record.at("files")) {
    const std::string p = f.at("path").get<std::string>();
    if (p.size() > 11 && p.substr(p.size() - 11) == ".object.pcd") cloud = data / p;
  }
  ASSERT_TRUE(fs::is_regular_file(cloud)) << cloud;

  const Result c = kinsim("classify " + model.string() + " " + cloud.string());
  ASSERT_EQ(c.code, 0) << c.err;
  const json cj = json::parse(c.out);
  EXPECT_EQ(cj.at("input"), "object");
  const std::string cls = cj.at("class").get<std::string>();
  EXPECT_TRUE(cls == "chair" || cls == "table") << cls;
  EXPECT_GT(cj.at("confidence").get<double>(), 0.0);
  EXPECT_LE(cj.at("confidence").get<double>(), 1.0);
  // A training view lies on the training views: novelty 0, never unknown.
  EXPECT_EQ(cj.at("novelty").get<double>(), 0.0);
  EXPECT_EQ(cj.at("svm_class"), cj.at("class"));

  // A training view finds itself (or a bit-identical mirror twin) first, at chi-square 0.
  const Result r = kinsim("recognize " + model.string() + " " + cloud.string() + " --k 3");
  ASSERT_EQ(r.code, 0) << r.err;
  const json rj = json::parse(r.out);
  ASSERT_EQ(rj.at("matches").size(), 3u);
  EXPECT_EQ(rj.at("novelty").get<double>(), 0.0);
  EXPECT_FALSE(rj.at("unknown").get<bool>());
  const json& best = rj.at("matches").at(0);
  EXPECT_EQ(best.at("chi_square").get<double>(), 0.0);
  EXPECT_EQ(best.at("instance"), record.at("instance"));
  EXPECT_LE(rj["matches"][0]["chi_square"].get<double>(),
            rj["matches"][1]["chi_square"].get<double>());
  EXPECT_LE(rj["matches"][1]["chi_square"].get<double>(),
            rj["matches"][2]["chi_square"].get<double>());

  // At its own distance only, re-ranked by its size (the manifest's camera pose): itself first,
  // at chi-square 0 and no size mismatch; the matches are all at the training distance, 1 m.
  const json& cam = record.at("camera_pose");
  std::string pose;
  for (const json& v : cam.at("position")) pose += " " + v.dump();
  for (const json& v : cam.at("orientation_wxyz")) pose += " " + v.dump();
  const Result s = kinsim("recognize " + model.string() + " " + cloud.string() +
                          " --k 4 --nearest-distance --rerank 8 --extent-weight 100 "
                          "--camera-pose" +
                          pose);
  ASSERT_EQ(s.code, 0) << s.err;
  const json sj = json::parse(s.out);
  ASSERT_EQ(sj.at("matches").size(), 4u);
  EXPECT_EQ(sj.at("searched_distance").get<double>(), 1.0);
  EXPECT_GT(sj.at("range").get<double>(), 0.5);
  EXPECT_LT(sj.at("range").get<double>(), 1.5);
  ASSERT_EQ(sj.at("extent").size(), 3u);
  EXPECT_EQ(sj["matches"][0]["chi_square"].get<double>(), 0.0);
  EXPECT_EQ(sj["matches"][0]["score"].get<double>(), 0.0);
  EXPECT_EQ(sj["matches"][0]["instance"], record.at("instance"));
  for (std::size_t i = 0; i + 1 < 4; ++i) {
    EXPECT_LE(sj["matches"][i]["score"].get<double>(), sj["matches"][i + 1]["score"].get<double>());
    EXPECT_GE(sj["matches"][i]["score"].get<double>(),
              sj["matches"][i]["chi_square"].get<double>());
  }

  // The same with the height profile in the score and the width out of the size: itself first
  // still, no mismatch; the query's profile is reported (share then width per band).
  const Result p = kinsim("recognize " + model.string() + " " + cloud.string() +
                          " --k 4 --rerank 8 --extent-weight 100 --extent-no-width "
                          "--profile-share-weight 64 --profile-width-weight 16 --camera-pose" +
                          pose);
  ASSERT_EQ(p.code, 0) << p.err;
  const json pj = json::parse(p.out);
  ASSERT_EQ(pj.at("profile").size(), 32u);
  ASSERT_EQ(pj.at("matches").size(), 4u);
  EXPECT_EQ(pj["matches"][0]["score"].get<double>(), 0.0);
  EXPECT_EQ(pj["matches"][0]["instance"], record.at("instance"));
  bool profile_counts = false;
  for (std::size_t i = 0; i + 1 < 4; ++i) {
    EXPECT_LE(pj["matches"][i]["score"].get<double>(), pj["matches"][i + 1]["score"].get<double>());
    profile_counts = profile_counts || pj["matches"][i + 1]["score"].get<double>() >
                                           pj["matches"][i + 1]["chi_square"].get<double>();
  }
  EXPECT_TRUE(profile_counts);

  // Bad input: one line naming the file and the cause.
  expect_one_line_failure(kinsim("recognize " + model.string() + " " + cloud.string() +
                                 " --rerank 8 --profile-share-weight 10"),
                          "needs --camera-pose");
  expect_one_line_failure(
      kinsim("recognize " + model.string() + " " + cloud.string() + " --profile-width-weight -1"),
      "--profile-width-weight: -1 is outside 0..1000000");
  expect_one_line_failure(kinsim("recognize " + model.string() + " " + cloud.string() + " --k 0"),
                          "--k: 0 is outside 1..100000");
  expect_one_line_failure(kinsim("recognize " + model.string() + " " + cloud.string() +
                                 " --rerank 8 --extent-weight 100"),
                          "needs --camera-pose");
  const fs::path junk = write("junk.vfh", "not a model\n");
  expect_one_line_failure(kinsim("classify " + junk.string() + " " + cloud.string()),
                          junk.string());
  expect_one_line_failure(
      kinsim("classify " + model.string() + " " + (dir_ / "missing.pcd").string()), "missing.pcd");
}

TEST_F(RecognitionCli, TrainRefusesBadSpecsBeforeWriting) {
  const fs::path spec = write("bad.yaml", std::string(kSpec) + "colour: red\n");
  const fs::path model = dir_ / "never.vfh";
  expect_one_line_failure(kinsim("train " + spec.string() + " --out " + model.string()),
                          "bad.yaml:8: unknown key 'colour'");
  EXPECT_FALSE(fs::exists(model));
  const fs::path one_class = write("one.yaml",
                                   "views: {azimuths_deg: [0], distances: [1.0]}\n"
                                   "models: [{generator: chair, split: train}]\n");
  expect_one_line_failure(kinsim("train " + one_class.string() + " --out " + model.string()),
                          "one.yaml");
  EXPECT_FALSE(fs::exists(model));
}

}  // namespace
