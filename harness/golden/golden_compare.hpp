#pragma once
/// How a golden case's recomputed JSON is compared with its checked-in file: exactly for hashes
/// of deterministic outputs, within stated tolerances for floating results. A difference is
/// reported as the first differing key (a JSON path) with both values, so a failure says what
/// changed without opening the file.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace kinsim::harness {

/// |now - golden| <= max(absolute, relative * |golden|).
struct Tolerance {
  double relative = 0;
  double absolute = 0;
};

/// What a comparison found: nothing (ok) or the first difference, e.g.
/// "criteria[3].measured: golden 0.00153, now 0.00161 (tolerance 1% or 1e-09)".
struct GoldenDifference {
  std::string path;  ///< JSON path of the differing value ("" for the whole document)
  std::string what;  ///< one line: the path, both values and the rule they broke
};

/// Per-path rule. `tolerance(path)` gives the tolerance for a number at `path` (nullopt: the
/// number must be equal); `ignore(path)` leaves a key out of the comparison (its subtree too).
struct CompareRule {
  std::function<std::optional<Tolerance>(const std::string& path)> tolerance;
  std::function<bool(const std::string& path)> ignore;
};

/// Every value equal (numbers too); keys named in `ignored_keys` are skipped at any depth.
CompareRule exact_rule(std::vector<std::string> ignored_keys = {});
/// Every number within `t`; strings, booleans, nulls, array lengths and key sets equal.
CompareRule tolerance_rule(Tolerance t, std::vector<std::string> ignored_keys = {});

/// The first difference between `golden` and `now` under `rule`, walking objects in key order
/// and arrays in index order; nullopt when they agree.
std::optional<GoldenDifference> first_difference(const nlohmann::json& golden,
                                                 const nlohmann::json& now,
                                                 const CompareRule& rule);

/// For cases that store both hashes and summary numbers: the summary numbers are compared first
/// (within `summary`; every key but the "sha256" ones), so a changed output is reported by
/// what a person can read; then every "sha256" value exactly.
std::optional<GoldenDifference> hashed_difference(const nlohmann::json& golden,
                                                  const nlohmann::json& now, Tolerance summary,
                                                  std::vector<std::string> ignored_keys = {});

/// An experiment's result.json ({"experiment", "metrics", "targets", "met"}) as a golden
/// result: metrics that are frame rates or times (keys starting with "fps" or ending in "_ms"
/// or "_s") removed, since they belong to benchmarks and change from run to run.
nlohmann::json experiment_golden(const nlohmann::json& result);
/// Experiments: "experiment", "targets" and "met" equal, every metric within `accuracy`
/// (absolute, on figures in 0..1 such as per-class accuracies).
std::optional<GoldenDifference> experiment_difference(const nlohmann::json& golden,
                                                      const nlohmann::json& now, double accuracy);

/// The key that golden files keep their provenance under ({"case", "command", ...}); never
/// compared.
inline constexpr const char* kGoldenRecordKey = "golden";

}  // namespace kinsim::harness
