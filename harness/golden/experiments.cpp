/// Experiments' accuracies as golden cases: every experiment `kinsim experiment` knows is one
/// case, run as `kinsim experiment NAME --out DIR` runs it (default subset, seed 1).

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "harness/experiments/experiment.hpp"
#include "harness/golden/golden_case.hpp"

namespace kinsim::harness {

GoldenCase experiment_case(const std::string& name, bool fast, double accuracy,
                           std::function<void(const std::filesystem::path&, int)> run) {
  GoldenCase c;
  c.name = "experiment_" + name;
  c.file = "experiment_" + name + ".json";
  c.fast = fast;
  c.what = "kinsim experiment " + name + ": metrics (timings left out), targets and whether met";
  c.compute = [name, run](const GoldenRun& r) {
    const std::filesystem::path dir = r.scratch / name;
    run(dir, r.threads);
    const std::filesystem::path file = dir / "result.json";
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file.string() + ": the experiment wrote no result.json");
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json result;
    try {
      result = nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(file.string() + ": not JSON: " + e.what());
    }
    if (!result.is_object() || !result.contains("metrics") || !result.contains("met"))
      throw std::runtime_error(file.string() + ": no \"metrics\" or \"met\"");
    return experiment_golden(result);
  };
  c.compare = [accuracy](const nlohmann::json& golden, const nlohmann::json& now) {
    return experiment_difference(golden, now, accuracy);
  };
  return c;
}

std::vector<GoldenCase> experiment_cases() {
  // Accuracies and rates are fractions of a few hundred samples or frames: 0.02 absorbs a
  // sample or two flipping where another CPU rounds a descriptor differently.
  constexpr double kAccuracy = 0.02;
  std::vector<GoldenCase> cases;
  for (const ExperimentDefinition& e : experiments())
    cases.push_back(experiment_case(e.name, false, kAccuracy,
                                    [&e](const std::filesystem::path& dir, int threads) {
                                      ExperimentOptions options;
                                      options.out = dir;
                                      options.threads = threads;
                                      options.progress = false;
                                      ExperimentResult result = e.run(options);
                                      result.name = e.name;
                                      write_experiment_result(options, result, 0.0);
                                    }));
  return cases;
}

}  // namespace kinsim::harness
