/// Experiments' accuracies as golden cases. An experiment joins with one line in
/// experiment_cases(), e.g.
///   cases.push_back(experiment_case("caran", false, 0.02, run_caran_experiment));
/// where run_caran_experiment(dir, threads) is what `kinsim experiment caran --out DIR` runs.

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "harness/golden_case.hpp"

namespace kinsim::cli {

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
  std::vector<GoldenCase> cases;
  // The experiments (caran, shapes, retrieval, tabletop, online) are added here.
  return cases;
}

}  // namespace kinsim::cli
