/// `kinsim classify MODEL CLOUD.pcd`: the class of a segmented object cloud by the model's VFH
/// SVM, as JSON on stdout.

#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "harness/command.hpp"
#include "harness/vfh_model_file.hpp"

namespace kinsim::cli {

namespace {

struct ClassifyArgs {
  std::string model, cloud;
  int threads = 0;
};

nlohmann::json classify_points(const recognition::VfhRecognizer& model,
                               const std::vector<Eigen::Vector3f>& points,
                               const Eigen::Vector3f& viewpoint, const std::string& what,
                               int threads) {
  const core::VfhSignature s = query_signature(model, points, viewpoint, what, threads);
  const recognition::ClassPrediction p = model.classify(s);
  std::size_t valid = 0;
  for (const Eigen::Vector3f& q : points) valid += q.allFinite();
  return {{"class", p.class_name}, {"confidence", p.confidence}, {"points", valid}};
}

void run_classify(const ClassifyArgs& a) {
  const recognition::VfhRecognizer model = load_vfh_model(a.model);
  const core::PcdCloud cloud = load_query_cloud(a.cloud);
  if (cloud.height > 1)
    throw UsageError(a.cloud +
                     ": an organized full frame; classify takes a segmented object cloud "
                     "(HEIGHT 1), such as a dataset's <key>.object.pcd");
  nlohmann::json out = {{"cloud", a.cloud}, {"model", a.model}, {"input", "object"}};
  out.update(classify_points(model, cloud.points, cloud.viewpoint, a.cloud, a.threads));
  std::printf("%s\n", out.dump(2).c_str());
}

}  // namespace

void add_classify_command(CLI::App& app) {
  auto a = std::make_shared<ClassifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "classify", "Classify a segmented object cloud with a kinsim train model (JSON on stdout)");
  cmd->add_option("model", a->model, "Model file from kinsim train")->required();
  cmd->add_option("cloud", a->cloud, "Object cloud (PCD, in the sensor's frame)")->required();
  cmd->add_option("--threads", a->threads, "Threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([a] { run_classify(*a); });
}

}  // namespace kinsim::cli
