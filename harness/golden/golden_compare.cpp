#include "harness/golden/golden_compare.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/numbers.hpp"

namespace kinsim::harness {

namespace {

using nlohmann::json;

/// The last key of a path: "a.b[2].c" -> "c"; "a[2]" -> "a".
std::string last_key(const std::string& path) {
  std::string p = path;
  while (!p.empty() && p.back() == ']') p.erase(p.rfind('['));
  const std::size_t dot = p.rfind('.');
  return dot == std::string::npos ? p : p.substr(dot + 1);
}

std::function<bool(const std::string&)> ignoring(std::vector<std::string> keys) {
  keys.push_back(kGoldenRecordKey);
  return [keys = std::move(keys)](const std::string& path) {
    return std::find(keys.begin(), keys.end(), last_key(path)) != keys.end();
  };
}

/// A value for a message: long strings (hashes) shortened to their first 16 characters.
std::string shown(const json& v) {
  if (v.is_string() && v.get<std::string>().size() > 20)
    return "\"" + v.get<std::string>().substr(0, 16) + "...\"";
  std::string s = v.dump();
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

std::string tolerance_text(const Tolerance& t) {
  return "tolerance " + general(100 * t.relative) + "% or " + general(t.absolute);
}

GoldenDifference differ(const std::string& path, const std::string& detail) {
  return {path, (path.empty() ? std::string("document") : path) + ": " + detail};
}

std::optional<GoldenDifference> walk(const json& g, const json& n, const CompareRule& rule,
                                     const std::string& path) {
  if (g.is_number() && n.is_number()) {
    const double a = g.get<double>(), b = n.get<double>();
    const std::optional<Tolerance> t = rule.tolerance ? rule.tolerance(path) : std::nullopt;
    if (!t) {
      if (g == n) return std::nullopt;
      return differ(path, "golden " + shown(g) + ", now " + shown(n));
    }
    if (std::abs(b - a) <= std::max(t->absolute, t->relative * std::abs(a))) return std::nullopt;
    return differ(path,
                  "golden " + shown(g) + ", now " + shown(n) + " (" + tolerance_text(*t) + ")");
  }
  if (g.type() != n.type())
    return differ(path, "golden " + shown(g) + ", now " + shown(n) + " (different types)");
  if (g.is_object()) {
    for (auto it = g.begin(); it != g.end(); ++it) {
      const std::string p = path.empty() ? it.key() : path + "." + it.key();
      if (rule.ignore && rule.ignore(p)) continue;
      if (!n.contains(it.key())) return differ(p, "in the golden file, missing now");
      if (auto d = walk(it.value(), n[it.key()], rule, p)) return d;
    }
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string p = path.empty() ? it.key() : path + "." + it.key();
      if (rule.ignore && rule.ignore(p)) continue;
      if (!g.contains(it.key())) return differ(p, "new (not in the golden file): " + shown(*it));
    }
    return std::nullopt;
  }
  if (g.is_array()) {
    const std::size_t common = std::min(g.size(), n.size());
    for (std::size_t i = 0; i < common; ++i)
      if (auto d = walk(g[i], n[i], rule, path + "[" + std::to_string(i) + "]")) return d;
    if (g.size() != n.size())
      return differ(path, "golden has " + std::to_string(g.size()) + " entries, now " +
                              std::to_string(n.size()));
    return std::nullopt;
  }
  if (g == n) return std::nullopt;
  return differ(path, "golden " + shown(g) + ", now " + shown(n));
}

bool timing_metric(const std::string& key) {
  auto ends = [&](const std::string& s) {
    return key.size() >= s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0;
  };
  return key.rfind("fps", 0) == 0 || ends("_ms") || ends("_s") || ends("_seconds");
}

}  // namespace

CompareRule exact_rule(std::vector<std::string> ignored_keys) {
  return {nullptr, ignoring(std::move(ignored_keys))};
}

CompareRule tolerance_rule(Tolerance t, std::vector<std::string> ignored_keys) {
  return {[t](const std::string&) { return std::optional<Tolerance>(t); },
          ignoring(std::move(ignored_keys))};
}

std::optional<GoldenDifference> first_difference(const json& golden, const json& now,
                                                 const CompareRule& rule) {
  return walk(golden, now, rule, "");
}

std::optional<GoldenDifference> hashed_difference(const json& golden, const json& now,
                                                  Tolerance summary,
                                                  std::vector<std::string> ignored_keys) {
  std::vector<std::string> without_hashes = ignored_keys;
  without_hashes.push_back("sha256");
  if (auto d = first_difference(golden, now, tolerance_rule(summary, without_hashes))) return d;
  if (auto d = first_difference(golden, now, exact_rule(ignored_keys))) {
    d->what += " (the summary numbers agree)";
    return d;
  }
  return std::nullopt;
}

json experiment_golden(const json& result) {
  // What a reviewer compares: the figures and the targets, not the run's timings, its
  // per-sample details or how long it took.
  json out = json::object();
  for (const char* key : {"experiment", "targets", "met", "seed", "full", "golden"})
    if (result.contains(key)) out[key] = result[key];
  json kept = json::object();
  if (result.contains("metrics") && result["metrics"].is_object())
    for (auto it = result["metrics"].begin(); it != result["metrics"].end(); ++it)
      if (!timing_metric(it.key())) kept[it.key()] = it.value();
  out["metrics"] = kept;
  return out;
}

std::optional<GoldenDifference> experiment_difference(const json& golden, const json& now,
                                                      double accuracy) {
  const json g = experiment_golden(golden), n = experiment_golden(now);
  // Whether a frame-rate target is met depends on the machine and its load, not on the code's
  // results: such an experiment's "met" is not part of its golden record.
  bool timed = false;
  if (g.contains("targets") && g["targets"].is_object())
    for (auto it = g["targets"].begin(); it != g["targets"].end(); ++it)
      timed |= timing_metric(it.key());
  for (const char* key : {"experiment", "met", "targets"}) {
    if (timed && std::string(key) == "met") continue;
    const json a = g.contains(key) ? g[key] : json(), b = n.contains(key) ? n[key] : json();
    if (auto d = first_difference(a, b, exact_rule())) {
      d->path = d->path.empty() ? key : std::string(key) + "." + d->path;
      d->what = d->path + d->what.substr(d->what.find(':'));
      return d;
    }
  }
  const json a = g.contains("metrics") ? g["metrics"] : json::object();
  const json b = n.contains("metrics") ? n["metrics"] : json::object();
  if (auto d = first_difference(a, b, tolerance_rule({0.0, accuracy}))) {
    d->path = d->path.empty() ? "metrics" : "metrics." + d->path;
    d->what = d->path + d->what.substr(d->what.find(':'));
    return d;
  }
  return std::nullopt;
}

}  // namespace kinsim::harness
