#pragma once
/// A golden case: a named, recomputable result checked in under golden/, and the rule that
/// decides whether a fresh run still agrees with it. `kinsim golden check` recomputes and
/// compares every case; `kinsim golden update` rewrites the files.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/golden/golden_compare.hpp"

namespace kinsim::harness {

/// What a case's computation may use.
struct GoldenRun {
  int threads = 0;                ///< 0: all cores
  std::filesystem::path scratch;  ///< an empty folder of its own, removed afterwards
};

struct GoldenCase {
  std::string name;   ///< --case NAME
  std::string file;   ///< under the golden folder, e.g. "frame_hashes_qvga.json"
  bool fast = false;  ///< in `golden check --fast` (what ctest runs; the fast set takes < 30 s)
  std::string what;   ///< one line for --list and the file's provenance record
  /// Recomputes the result (a JSON object); throws on failure.
  std::function<nlohmann::json(const GoldenRun&)> compute;
  /// The first difference of a recomputed result from the golden one, or nullopt.
  std::function<std::optional<GoldenDifference>(const nlohmann::json& golden,
                                                const nlohmann::json& now)>
      compare;
};

/// Every case, in the order check runs them. Each family lives in its own file:
/// golden_frames.cpp, golden_noise.cpp, golden_motion.cpp, golden_descriptors.cpp,
/// golden_experiments.cpp.
std::vector<GoldenCase> golden_cases();

std::vector<GoldenCase> frame_hash_cases();
std::vector<GoldenCase> noise_validation_cases();
std::vector<GoldenCase> motion_detection_cases();
std::vector<GoldenCase> descriptor_cases();
std::vector<GoldenCase> experiment_cases();

/// An experiment as a golden case: `run(dir, threads)` runs `kinsim experiment NAME`'s code
/// with its output folder `dir`, which then holds result.json ({"experiment", "metrics",
/// "targets", "met"}). The golden file keeps result.json without its timings; check requires
/// the same targets and `met`, and every metric within `accuracy` (absolute).
GoldenCase experiment_case(const std::string& name, bool fast, double accuracy,
                           std::function<void(const std::filesystem::path& dir, int threads)> run);

}  // namespace kinsim::harness
