/// The machine record of bench.json: what a reader needs to compare two runs.

#include <sys/utsname.h>

#include <array>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>
#include <thread>

#include "common/parallel.hpp"
#include "harness/bench/bench_suite.hpp"
#include "render/io/sha256.hpp"

#ifndef KINSIM_VERSION
#define KINSIM_VERSION "0.0.0"
#endif
#ifndef KINSIM_BUILD_TYPE
#define KINSIM_BUILD_TYPE "unknown"
#endif
#ifndef KINSIM_SOURCE_DIR
#define KINSIM_SOURCE_DIR "."
#endif

namespace kinsim::harness {

namespace {

/// The value of the first line of `file` starting with `key`, after the ':' or '='.
std::string field(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) {
      std::string v = line.substr(line.find_first_of(":=") + 1);
      v.erase(0, v.find_first_not_of(" \t\""));
      while (!v.empty() && (v.back() == '"' || v.back() == ' ')) v.pop_back();
      return v;
    }
  return "";
}

/// The first line a shell command prints ("" when it fails).
std::string first_line(const std::string& command) {
  FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return "";
  std::array<char, 256> buf{};
  std::string out = std::fgets(buf.data(), buf.size(), pipe) ? buf.data() : "";
  ::pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

/// The clone GCC's resolver picks for KINSIM_SIMD_CLONES functions on this CPU.
std::string simd_level() {
#if defined(KINSIM_NO_CLONES) || !defined(__x86_64__)
  return "baseline (no clones)";
#else
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return "avx512f";
  if (__builtin_cpu_supports("avx2")) return "avx2";
  return "x86-64 baseline";
#endif
}

}  // namespace

nlohmann::json machine_record(int threads) {
  nlohmann::json m;
  m["cpu"] = field("/proc/cpuinfo", "model name");
  m["cores"] = std::thread::hardware_concurrency();
  m["threads_used"] = resolve_threads(threads);
  const std::string mem = field("/proc/meminfo", "MemTotal");
  m["memory_gib"] = mem.empty() ? 0.0 : std::stod(mem) / (1024.0 * 1024.0);
  m["os"] = field("/etc/os-release", "PRETTY_NAME");
  utsname u{};
  if (::uname(&u) == 0) m["kernel"] = std::string(u.release);
#if defined(__clang__)
  m["compiler"] = "clang " __clang_version__;
#elif defined(__GNUC__)
  m["compiler"] = "GCC " __VERSION__;
#endif
  m["build_type"] = KINSIM_BUILD_TYPE;
  m["simd"] = simd_level();
  m["sha256_hardware"] = Sha256::hardware_accelerated();
  m["kinsim_version"] = KINSIM_VERSION;
  const std::string git = "git -C '" + std::string(KINSIM_SOURCE_DIR) + "' ";
  const std::string commit = first_line(git + "rev-parse HEAD");
  m["git_commit"] = commit.empty() ? nlohmann::json(nullptr) : nlohmann::json(commit);
  if (!commit.empty()) m["git_dirty"] = !first_line(git + "status --porcelain").empty();
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  m["date"] = date;
  return m;
}

}  // namespace kinsim::harness
