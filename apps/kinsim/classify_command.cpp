/// `kinsim classify MODEL CLOUD.pcd`: the class of a segmented object cloud by the model's VFH
/// SVM, as JSON on stdout. An organized full frame is segmented first (dominant plane removed,
/// Euclidean clusters: recognition/segmentation) and each cluster classified.

#include <memory>

#include "apps/kinsim/commands.hpp"
#include "harness/tools/model_tools.hpp"

namespace kinsim::cli {

void add_classify_command(CLI::App& app) {
  auto a = std::make_shared<ClassifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "classify",
      "Classify an object cloud, or each object of a full frame, with a kinsim train model (JSON)");
  cmd->add_option("model", a->model, "Model file from kinsim train")->required();
  cmd->add_option("cloud", a->cloud, "Object cloud (PCD, in the sensor's frame)")->required();
  cmd->add_option("--min-cluster", a->min_cluster,
                  "Full frames: the smallest cluster (points) taken for an object")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", a->threads, "Threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([a] { run_classify(*a); });
}

}  // namespace kinsim::cli
