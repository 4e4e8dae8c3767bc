#pragma once
/// `kinsim bench SUITE`: one suite, or every suite with its report (bench_all).

#include <string>

#include "harness/bench/bench.hpp"
#include "harness/bench/bench_suite.hpp"

namespace kinsim::harness {

struct BenchRunOptions {
  std::string suite = "render";   ///< render, core, motion, pipeline or all
  std::string out = "out/bench";  ///< all: folder for bench.json, report.html, report.md, plots
  BenchOptions bench;             ///< scene, sensor, threads, frames and the JSON file
  CoreBenchOptions core;          ///< core: cloud, radii, sections, repeats, plots
  BenchAllOptions all;            ///< all: quick
};

/// Runs the suite, prints its tables and writes the JSON file when one is named.
void run_bench(const BenchRunOptions& options);

}  // namespace kinsim::harness
