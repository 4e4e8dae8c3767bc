/// kinsim bench SUITE: prints a table, optionally writes JSON.

#include <memory>

#include "apps/kinsim/commands.hpp"
#include "harness/bench/bench_run.hpp"

namespace kinsim::cli {

void add_bench_command(CLI::App& app) {
  auto r = std::make_shared<BenchRunOptions>();
  BenchOptions* o = &r->bench;
  CoreBenchOptions* core = &r->core;
  BenchAllOptions* all = &r->all;
  CLI::App* cmd =
      app.add_subcommand("bench", "Benchmarks (medians; ratios measured in the same run)");
  cmd->add_option("suite", r->suite,
                  "Suite: render (the virtual Kinect), core (vs PCL 1.13; motion detection "
                  "included), motion (motion detection alone), pipeline (the online "
                  "moving-shape system's stages) or all (every suite, with DIR/bench.json, "
                  "report.html and report.md)")
      ->check(CLI::IsMember({"render", "core", "motion", "pipeline", "all"}));
  cmd->add_option("--out", r->out, "all: folder for bench.json, report.html, report.md, plots");
  cmd->add_flag("--quick", all->quick,
                "all: fewer frames, radii and repeats (the whole run in about a minute)");
  cmd->add_option("--scene", o->scene.scene, "Scene YAML (default: the built-in default scene)");
  cmd->add_option("--sensor", o->sensor, "kinect-vga or kinect-qvga (default: both)");
  cmd->add_option("--threads", o->threads, "Threads (0 = all cores)");
  cmd->add_option("--frames", o->frames, "render: timed frames per configuration (>= 20)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--json", o->json, "Also write the results as JSON to this file");
  cmd->add_option("--cloud", core->cloud,
                  "core: a real organized frame (.pcd) instead of the rendered one; QVGA bins "
                  "it 2x2");
  cmd->add_option("--radii", core->radii,
                  "core: radii in metres, comma-separated (default: 0.01,0.02,0.03,0.05 for "
                  "normals, 0.03 for PFH, 0.02 for FPFH)")
      ->delimiter(',');
  cmd->add_option("--sections", core->sections,
                  "core: comma-separated subset of normals-exact, normals-fast, pfh, fpfh, motion")
      ->delimiter(',');
  cmd->add_option("--repeat", core->repeat, "core: timed kinsim runs per measurement (median)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--pcl-repeat", core->pcl_repeat,
                  "core: timed runs of the slow PCL baselines (median)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--load", core->load,
                  "core: busy threads (a CPU- and memory-bound loop) kept running on other cores "
                  "while kinsim, PCL and Open3D are timed, to measure under a shared machine's "
                  "load (default 0)")
      ->check(CLI::Range(0, 256));
  cmd->add_option("--plots", core->plots, "core: directory for SVG plots of time vs radius");
  cmd->callback([r] { run_bench(*r); });
}

}  // namespace kinsim::cli
