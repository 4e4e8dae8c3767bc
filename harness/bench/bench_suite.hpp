#pragma once
/// kinsim bench all: every suite in one run, written as DIR/bench.json (each suite's JSON
/// under its name, plus the machine), DIR/report.html (self-contained, inline SVG plots) and
/// DIR/report.md (tables, links to the SVGs beside it).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/scene_overrides.hpp"

namespace kinsim::harness {

struct BenchAllOptions {
  std::filesystem::path out = "out/bench";
  bool quick = false;  ///< fewer frames, radii and repeats: the whole run in about a minute
  int threads = 0;
  SceneOverrides scene;
};

/// A table of the report: rendered as HTML and as Markdown.
struct ReportTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

/// One suite: what `kinsim bench NAME` measures, run with the options of `bench all`.
struct BenchSuite {
  std::string name;  ///< its key in bench.json
  std::string what;  ///< one line for the report
  /// Runs the suite; plots it writes go to options.out.
  std::function<nlohmann::json(const BenchAllOptions& options)> run;
  /// The report's tables of the suite's JSON (absent: the JSON is shown as it is).
  std::function<std::vector<ReportTable>(const nlohmann::json& result)> tables;
  /// SVG files (names under options.out) the suite wrote, in the report's order.
  std::function<std::vector<std::string>(const nlohmann::json& result)> plots;
};

/// The suites `bench all` runs, in order: render, core, motion, pipeline. A new suite joins
/// with one entry in bench_suites.cpp.
const std::vector<BenchSuite>& bench_suites();

/// CPU model, cores, memory, OS, compiler, build type, SIMD level in use, kinsim version, git
/// commit (when the source tree is a git checkout), date (UTC).
nlohmann::json machine_record(int threads);

/// report.html and report.md in `dir`, from bench.json's object.
void write_bench_report(const std::filesystem::path& dir, const nlohmann::json& bench);

/// Runs every suite and writes the three files; returns bench.json's object.
nlohmann::json bench_all(const BenchAllOptions& options);

}  // namespace kinsim::harness
