#pragma once
/// `kinsim experiment NAME`: the seeds' experiments re-run on rendered data. Each experiment is
/// one function from options to a result; the command writes DIR/result.json, DIR/result.md and
/// the plots, and exits non-zero when a target is missed.

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace kinsim::harness {

struct ExperimentOptions {
  std::filesystem::path out;  ///< DIR: the experiment may keep datasets and models under it
  bool full = false;          ///< the whole protocol instead of the representative subset
  int threads = 0;            ///< 0: all cores
  std::uint64_t seed = 1;
  bool progress = true;  ///< progress lines on stderr
};

struct ExperimentResult {
  std::string name;
  nlohmann::json metrics = nlohmann::json::object();  ///< per_class_accuracy, fps_qvga, ...
  nlohmann::json targets = nlohmann::json::object();  ///< the issue's floors, same keys
  bool met = false;
  nlohmann::json details = nlohmann::json::object();  ///< confusion matrices, protocol, sizes
  std::string markdown;  ///< the tables of result.md (beside the seeds' figures)
  std::vector<std::pair<std::string, std::string>> plots;  ///< file name, SVG document
};

using ExperimentFunction = ExperimentResult (*)(const ExperimentOptions&);

struct ExperimentDefinition {
  const char* name;
  const char* summary;  ///< one line for --help
  ExperimentFunction run;
};

ExperimentResult run_shapes_experiment(const ExperimentOptions& options);
ExperimentResult run_online_experiment(const ExperimentOptions& options);
ExperimentResult run_tabletop_experiment(const ExperimentOptions& options);
ExperimentResult run_caran_experiment(const ExperimentOptions& options);
ExperimentResult run_retrieval_experiment(const ExperimentOptions& options);

/// Every experiment, in the order the help lists them.
const std::vector<ExperimentDefinition>& experiments();
const ExperimentDefinition* find_experiment(const std::string& name);

/// DIR/result.json ({"experiment", "metrics", "targets", "met", "details", "full", "seed",
/// "seconds"}), DIR/result.md and the plots, each written atomically.
void write_experiment_result(const ExperimentOptions& options, const ExperimentResult& result,
                             double seconds);

/// `kinsim experiment NAME`: which experiment, and how.
struct ExperimentRunOptions {
  std::string name;
  std::string out;  ///< empty: out/experiment/NAME
  bool full = false;
  std::uint64_t seed = 1;
  int threads = 0;
  bool quiet = false;
};

/// Runs the named experiment, writes its result files and prints its tables; throws UsageError
/// for an unknown name or a missed target.
void run_experiment(const ExperimentRunOptions& options);

}  // namespace kinsim::harness
