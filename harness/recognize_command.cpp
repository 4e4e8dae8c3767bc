/// `kinsim recognize MODEL CLOUD.pcd [--k K]`: the K training views nearest to a segmented
/// object cloud by the chi-square distance of their VFHs (class, instance, pose, distance), as
/// JSON on stdout.

#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "harness/command.hpp"
#include "harness/vfh_model_file.hpp"

namespace kinsim::cli {

namespace {

struct RecognizeArgs {
  std::string model, cloud;
  int k = 5;
  int threads = 0;
};

void run_recognize(const RecognizeArgs& a) {
  if (a.k < 1) throw UsageError("--k must be >= 1");
  const recognition::VfhRecognizer model = load_vfh_model(a.model);
  const core::PcdCloud cloud = load_query_cloud(a.cloud);
  if (cloud.height > 1)
    throw UsageError(a.cloud +
                     ": an organized full frame; recognize takes a segmented object "
                     "cloud (HEIGHT 1), such as a dataset's <key>.object.pcd");
  const core::VfhSignature s =
      query_signature(model, cloud.points, cloud.viewpoint, a.cloud, a.threads);
  nlohmann::json matches = nlohmann::json::array();
  std::size_t rank = 1;
  for (const recognition::ViewMatch& m : model.nearest(s, static_cast<std::size_t>(a.k))) {
    const auto& p = m.view->object_in_camera;
    matches.push_back(
        {{"rank", rank++},
         {"class", m.view->class_name},
         {"instance", m.view->instance},
         {"sample", m.view->sample},
         {"sensor", m.view->sensor},
         {"azimuth_deg", m.view->azimuth_deg},
         {"distance", m.view->distance},
         {"object_in_camera",
          {{"position", {p[0], p[1], p[2]}}, {"orientation_wxyz", {p[3], p[4], p[5], p[6]}}}},
         {"chi_square", m.distance}});
  }
  const nlohmann::json out = {
      {"cloud", a.cloud}, {"model", a.model}, {"k", a.k}, {"matches", matches}};
  std::printf("%s\n", out.dump(2).c_str());
}

}  // namespace

void add_recognize_command(CLI::App& app) {
  auto a = std::make_shared<RecognizeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "recognize",
      "The nearest training views of a segmented object cloud (class, instance, pose; JSON)");
  cmd->add_option("model", a->model, "Model file from kinsim train")->required();
  cmd->add_option("cloud", a->cloud, "Object cloud (PCD, in the sensor's frame)")->required();
  cmd->add_option("--k", a->k, "Number of views")->capture_default_str();
  cmd->add_option("--threads", a->threads, "Threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([a] { run_recognize(*a); });
}

}  // namespace kinsim::cli
