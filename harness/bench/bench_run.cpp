#include "harness/bench/bench_run.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"

namespace kinsim::harness {

void run_bench(const BenchRunOptions& o) {
  const BenchOptions& bench = o.bench;
  if (o.suite == "all") {
    BenchAllOptions every = o.all;
    every.out = o.out;
    every.threads = bench.threads;
    every.scene = bench.scene;
    const nlohmann::json report = bench_all(every);
    if (!bench.json.empty()) write_file_atomic(bench.json, report.dump(2) + "\n");
    return;
  }
  CoreBenchOptions core = o.core;
  nlohmann::json result;
  if (o.suite == "core") {
    core.scene.scene = bench.scene.scene;
    core.sensor = bench.sensor;
    core.threads = bench.threads;
    // Motion detection times a rendered sequence, not the one cloud the other sections share.
    std::vector<std::string>& sections = core.sections;
    const auto motion = std::find(sections.begin(), sections.end(), "motion");
    const bool all = sections.empty(), with_motion = all || motion != sections.end();
    if (motion != sections.end()) sections.erase(motion);
    if (all || !sections.empty()) result["core"] = bench_core(core);
    if (with_motion && core.cloud.empty()) {
      const nlohmann::json motion_figures = bench_motion(bench);
      for (auto it = motion_figures.begin(); it != motion_figures.end(); ++it)
        result["core"][it.key()]["motion"] = it.value();
    }
  }
  if (o.suite == "render") result["render"] = bench_render(bench);
  if (o.suite == "motion") result["motion"] = bench_motion(bench);
  if (o.suite == "pipeline") result["pipeline"] = bench_pipeline(bench);
  if (!bench.json.empty()) write_file_atomic(bench.json, result.dump(2) + "\n");
}

}  // namespace kinsim::harness
