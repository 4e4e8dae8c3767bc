/// The golden checks' runs: recompute the golden cases and compare them with golden/, or rewrite
/// the files (atomically, so a reviewer sees the change as a diff).

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "common/stopwatch.hpp"
#include "harness/golden/golden_case.hpp"
#include "harness/golden/golden_run.hpp"
#include "harness/usage.hpp"
#include "common/atomic_file.hpp"

#ifndef KINSIM_VERSION
#define KINSIM_VERSION "0.0.0"
#endif

namespace kinsim::harness {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<GoldenCase> selected(const GoldenOptions& a) {
  std::vector<GoldenCase> all = golden_cases();
  for (const std::string& name : a.cases)
    if (std::none_of(all.begin(), all.end(), [&](const GoldenCase& c) { return c.name == name; })) {
      std::string names;
      for (const GoldenCase& c : all) names += (names.empty() ? "" : ", ") + c.name;
      throw UsageError("--case: unknown golden case '" + name + "' (cases: " + names + ")");
    }
  std::vector<GoldenCase> out;
  for (GoldenCase& c : all) {
    const bool named = std::count(a.cases.begin(), a.cases.end(), c.name) > 0;
    if (a.cases.empty() ? (!a.fast || c.fast) : named) out.push_back(std::move(c));
  }
  return out;
}

/// The provenance every golden file carries (never compared): the command that remakes it.
json record(const GoldenCase& c) {
  return {{"case", c.name},
          {"command", "kinsim golden update --case " + c.name},
          {"what", c.what},
          {"kinsim_version", KINSIM_VERSION}};
}

/// A scratch folder for one case, removed when it goes out of scope.
struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& name)
      : dir(fs::temp_directory_path() /
            ("kinsim_golden_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

json compute(const GoldenCase& c, int threads) {
  Scratch scratch(c.name);
  json result = c.compute(GoldenRun{threads, scratch.dir});
  if (!result.is_object()) throw std::runtime_error("result is not a JSON object");
  return result;
}

json read_golden(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + " missing (run kinsim golden update)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return json::parse(text.str());
  } catch (const json::exception& e) {
    throw std::runtime_error(file.string() + ": not JSON: " + e.what());
  }
}

}  // namespace

void run_golden_check(const GoldenOptions& a) {
  const std::vector<GoldenCase> cases = selected(a);
  int failed = 0;
  Stopwatch total;
  for (const GoldenCase& c : cases) {
    Stopwatch sw;
    const fs::path file = fs::path(a.golden_dir) / c.file;
    std::string verdict;
    try {
      const json golden = read_golden(file);
      const json now = compute(c, a.threads);
      if (const auto d = c.compare(golden, now)) verdict = d->what;
    } catch (const std::exception& e) {
      verdict = e.what();
    }
    if (verdict.empty()) {
      std::printf("ok      %-20s %6.1f s\n", c.name.c_str(), sw.seconds());
    } else {
      ++failed;
      std::printf("FAILED  %-20s %6.1f s  %s: %s\n", c.name.c_str(), sw.seconds(),
                  file.string().c_str(), verdict.c_str());
    }
    std::fflush(stdout);
  }
  std::printf("%zu of %zu golden cases ok in %.1f s\n", cases.size() - failed, cases.size(),
              total.seconds());
  if (failed)
    throw std::runtime_error("golden check: " + std::to_string(failed) + " of " +
                             std::to_string(cases.size()) + " cases FAILED");
}

void run_golden_update(const GoldenOptions& a) {
  const std::vector<GoldenCase> cases = selected(a);
  // Every case is computed before any file is written: a failing case changes nothing.
  std::vector<std::string> texts;
  for (const GoldenCase& c : cases) {
    Stopwatch sw;
    json result;
    try {
      result = compute(c, a.threads);
    } catch (const std::exception& e) {
      throw std::runtime_error("golden update: " + c.name + ": " + e.what() +
                               " (no golden file written)");
    }
    result[kGoldenRecordKey] = record(c);
    texts.push_back(result.dump(2) + "\n");
    std::printf("computed %-20s %6.1f s\n", c.name.c_str(), sw.seconds());
    std::fflush(stdout);
  }
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const fs::path file = fs::path(a.golden_dir) / cases[k].file;
    write_file_atomic(file, texts[k]);
    std::printf("wrote   %s\n", file.string().c_str());
  }
}

void run_golden_list(const GoldenOptions& a) {
  for (const GoldenCase& c : selected(a))
    std::printf("%-20s %-26s %-5s %s\n", c.name.c_str(), c.file.c_str(), c.fast ? "fast" : "",
                c.what.c_str());
}

}  // namespace kinsim::harness
