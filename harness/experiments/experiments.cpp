/// The experiments' table, their result files and `kinsim experiment NAME`'s run.

#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "common/stopwatch.hpp"
#include "harness/experiments/experiment.hpp"
#include "harness/usage.hpp"
#include "common/atomic_file.hpp"

namespace kinsim::harness {

const std::vector<ExperimentDefinition>& experiments() {
  static const std::vector<ExperimentDefinition> table = {
      {"caran", "VFH + SVM: clean training views, noisy unseen furniture in a room (Caran Table 1)",
       &run_caran_experiment},
      {"shapes", "per-point primitive shape classes: k-means on PFH vs SVM", run_shapes_experiment},
      {"retrieval", "VFH + chi-square kd-tree: self-retrieval and unseen views' top 3 (Kebüde)",
       &run_retrieval_experiment},
      {"tabletop", "KTH: CVFH on CAD views, cluttered tables, method A vs B", run_tabletop_experiment},
      {"online", "the moving-shape system end to end: fps and classification rate", run_online_experiment},
  };
  return table;
}

const ExperimentDefinition* find_experiment(const std::string& name) {
  for (const auto& e : experiments())
    if (name == e.name) return &e;
  return nullptr;
}

void write_experiment_result(const ExperimentOptions& options, const ExperimentResult& result,
                             double seconds) {
  namespace fs = std::filesystem;
  fs::create_directories(options.out);
  nlohmann::json j = {{"experiment", result.name}, {"metrics", result.metrics},
                      {"targets", result.targets}, {"met", result.met},
                      {"full", options.full},      {"seed", options.seed},
                      {"seconds", seconds},        {"details", result.details}};
  write_file_atomic(options.out / "result.json", j.dump(2) + "\n");
  std::string md = "# Experiment `" + result.name + "`\n\n" + result.markdown;
  if (!result.plots.empty()) {
    md += "\n## Plots\n\n";
    for (const auto& [file, svg] : result.plots) md += "![" + file + "](" + file + ")\n";
  }
  md += std::string("\nTargets ") + (result.met ? "met" : "NOT met") + ". Command: `" +
        command_line() + "`\n";
  write_file_atomic(options.out / "result.md", md);
  for (const auto& [file, svg] : result.plots) write_file_atomic(options.out / file, svg);
}

void run_experiment(const ExperimentRunOptions& args) {
  const ExperimentDefinition* definition = find_experiment(args.name);
  if (!definition) {
    std::string known;
    for (const auto& e : experiments()) known += std::string(known.empty() ? "" : ", ") + e.name;
    throw UsageError("unknown experiment '" + args.name + "' (known: " + known + ")");
  }
  ExperimentOptions options;
  options.out = args.out.empty() ? std::filesystem::path("out/experiment") / args.name
                                 : std::filesystem::path(args.out);
  options.full = args.full;
  options.seed = args.seed;
  options.threads = args.threads;
  options.progress = !args.quiet;
  Stopwatch clock;
  ExperimentResult result = definition->run(options);
  result.name = definition->name;
  const double seconds = clock.seconds();
  write_experiment_result(options, result, seconds);
  std::printf("%s", result.markdown.c_str());
  std::printf("experiment %s: targets %s (%.1f s); %s\n", definition->name,
              result.met ? "met" : "NOT met", seconds,
              (options.out / "result.json").string().c_str());
  if (!result.met) throw UsageError("experiment " + args.name + " missed a target");
}

}  // namespace kinsim::harness
