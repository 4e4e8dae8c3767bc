/// `kinsim train SPEC.yaml --out MODEL [--data DIR]`: render (or reuse) a dataset spec's
/// training samples, describe each object view by its VFH, train the SVM (C, gamma by
/// cross-validation on those views) and the chi-square view index, and write MODEL: one file
/// (recognition/global/vfh_recognizer.hpp), written to a temporary name and renamed.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "dataset/dataset_generator.hpp"
#include "harness/dataset_views.hpp"
#include "harness/progress.hpp"
#include "harness/tools/model_tools.hpp"
#include "harness/usage.hpp"
#include "recognition/global/vfh_recognizer.hpp"

namespace kinsim::harness {

void run_train(const TrainOptions& a) {
  if (a.out.empty()) throw UsageError("train: --out MODEL is required");
  if (a.folds < 2) throw UsageError("--folds must be >= 2");
  if (std::filesystem::is_directory(a.out))
    throw UsageError(a.out + ": is a folder; MODEL is one file");
  // Every input problem shows before anything is rendered or written.
  const DatasetSpec spec = load_dataset_spec(a.spec);
  std::vector<std::string> warnings;
  const DatasetPlan plan = plan_dataset(spec, &warnings);
  for (const std::string& w : warnings) std::fprintf(stderr, "kinsim: warning: %s\n", w.c_str());
  std::vector<std::string> splits = a.splits;
  if (splits.empty())
    for (const DatasetInstance& i : plan.instances)
      if (i.split == "train") splits = {"train"};
  const auto chosen = [&](const DatasetInstance& i) {
    return splits.empty() || std::find(splits.begin(), splits.end(), i.split) != splits.end();
  };
  long selected = 0;
  for (const DatasetSample& s : plan.samples) selected += chosen(plan.instances[s.instance]);
  if (selected == 0) throw UsageError(a.spec + ": no model has the split(s) asked for");

  DatasetRunOptions run;
  run.out = a.data.empty() ? a.out + ".dataset" : a.data;
  run.threads = a.threads;
  {
    Progress progress("render", static_cast<long>(plan.samples.size()), "samples");
    generate_dataset(spec, plan, run, [&](std::size_t done, std::size_t) {
      progress.step(static_cast<long>(done));
    });
  }
  std::vector<DatasetView> views;
  {
    Progress progress("describe", selected, "views");
    views = read_dataset_views(run.out, splits, {}, a.threads, [&](std::size_t d, std::size_t) {
      progress.step(static_cast<long>(d));
    });
  }
  recognition::VfhViewDatabase db = view_database(views);
  recognition::SvmTrainingOptions svm;
  svm.folds = a.folds;
  svm.threads = a.threads;
  svm.seed = spec.seed;
  recognition::VfhRecognizer model = [&] {
    try {
      return recognition::VfhRecognizer::train(std::move(db), {}, svm);
    } catch (const std::invalid_argument& e) {
      throw UsageError(a.spec + ": " + e.what());
    }
  }();
  // The open-set limit: how far from the training views a new instance of a trained class
  // comes; classify calls what lies beyond it unknown.
  model.measure_novelty_gate(a.novelty_quantile);
  write_file_atomic(a.out, model.serialize());

  nlohmann::json skipped = nlohmann::json::array();
  for (const DatasetView& v : views)
    if (!v.signature) skipped.push_back({{"sample", v.record.sample}, {"why", v.skipped}});
  const auto& cv = model.svm().cross_validation();
  const nlohmann::json summary = {{"model", a.out},
                                  {"format", "one file (kinsim-vfh-model 1)"},
                                  {"dataset", run.out.string()},
                                  {"splits", splits},
                                  {"classes", model.database().classes()},
                                  {"views", model.database().size()},
                                  {"skipped", skipped},
                                  {"svm",
                                   {{"c", model.svm().parameters().c},
                                    {"gamma", model.svm().parameters().gamma},
                                    {"cv_folds", a.folds},
                                    {"cv_accuracy", cv.best_accuracy},
                                    {"support_vectors", model.svm().support_vectors()}}},
                                  {"novelty",
                                   {{"quantile", model.novelty_gate()->quantile},
                                    {"limit", model.novelty_gate()->limit},
                                    {"held_out", model.novelty_gate()->held_out}}}};
  std::printf("%s\n", summary.dump(2).c_str());
}

}  // namespace kinsim::harness
