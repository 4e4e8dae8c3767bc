/// kinsim bench SUITE: prints a table, optionally writes JSON.

#include <cstdio>
#include <memory>

#include "harness/bench.hpp"
#include "harness/command.hpp"
#include "render/io/atomic_file.hpp"

namespace kinsim::cli {

void add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto suite = std::make_shared<std::string>("render");
  CLI::App* cmd =
      app.add_subcommand("bench", "Benchmarks (medians; ratios measured in the same run)");
  cmd->add_option("suite", *suite, "Suite: render or motion")
      ->check(CLI::IsMember({"render", "motion"}));
  cmd->add_option("--scene", o->scene.scene, "Scene YAML (default: the built-in default scene)");
  cmd->add_option("--sensor", o->sensor, "kinect-vga or kinect-qvga (default: both)");
  cmd->add_option("--threads", o->threads, "Threads (0 = all cores)");
  cmd->add_option("--frames", o->frames, "Timed frames per configuration (>= 20)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--json", o->json, "Also write the results as JSON to this file");
  cmd->callback([o, suite] {
    nlohmann::json result;
    if (*suite == "render") result["render"] = bench_render(*o);
    if (*suite == "motion") result["motion"] = bench_motion(*o);
    if (!o->json.empty()) write_file_atomic(o->json, result.dump(2) + "\n");
  });
}

}  // namespace kinsim::cli
