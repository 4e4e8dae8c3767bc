#pragma once
/// Runs the kinsim binary as scripts do, and compares folders file by file.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/scratch_dir.hpp"

namespace kinsim::testing {

struct KinsimRun {
  int code = -1;
  std::string out, err;
};

/// `kinsim ARGS` with stdout and stderr captured separately.
inline KinsimRun run_kinsim(const std::string& args) {
  static int counter = 0;
  const std::filesystem::path err =
      std::filesystem::temp_directory_path() /
      ("kinsim_run_err_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string cmd = std::string(KINSIM_BINARY) + " " + args + " 2>" + err.string();
  KinsimRun r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(err);
  std::filesystem::remove(err);
  return r;
}

/// The project's rule for bad input: a non-zero exit and exactly one line on stderr that
/// names the cause (`part`).
inline void expect_one_line_error(const KinsimRun& r, const std::string& args,
                                  const std::string& part) {
  EXPECT_NE(r.code, 0) << args;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
}

/// Every regular file under `dir`, relative path -> bytes.
inline std::map<std::string, std::string> folder_contents(const std::filesystem::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      out[std::filesystem::relative(e.path(), dir).generic_string()] = slurp(e.path());
  return out;
}

}  // namespace kinsim::testing
