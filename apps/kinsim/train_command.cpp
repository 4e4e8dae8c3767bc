/// `kinsim train SPEC.yaml --out MODEL [--data DIR]`: render (or reuse) a dataset spec's
/// training samples, describe each object view by its VFH, train the SVM (C, gamma by
/// cross-validation on those views) and the chi-square view index, and write MODEL: one file
/// (recognition/global/vfh_recognizer.hpp), written to a temporary name and renamed.

#include <memory>

#include "apps/kinsim/commands.hpp"
#include "harness/tools/model_tools.hpp"

namespace kinsim::cli {

void add_train_command(CLI::App& app) {
  auto a = std::make_shared<TrainOptions>();
  CLI::App* cmd = app.add_subcommand(
      "train", "Train the VFH recognizers (SVM and chi-square nearest views) on a dataset spec");
  cmd->add_option("spec", a->spec, "Dataset spec YAML (kinsim dataset's)")->required();
  cmd->add_option("--out", a->out, "Model file to write")->required();
  cmd->add_option("--data", a->data,
                  "Dataset folder to render into or reuse (default MODEL.dataset)");
  cmd->add_option("--split", a->splits,
                  "Splits to train on (default: train when the spec has it, else all)");
  cmd->add_option("--folds", a->folds, "Cross-validation folds for C and gamma")
      ->capture_default_str();
  cmd->add_option("--novelty-quantile", a->novelty_quantile,
                  "Open-set limit: the quantile of held-out instances' distances to the training "
                  "views beyond which classify says unknown")
      ->capture_default_str();
  cmd->add_option("--threads", a->threads,
                  "Threads (0 = all cores); the model does not depend on it")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([a] { run_train(*a); });
}

}  // namespace kinsim::cli
