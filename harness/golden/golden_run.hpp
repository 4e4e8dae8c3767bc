#pragma once
/// `kinsim golden check|update|--list`: the golden cases recomputed and compared with their
/// files in golden/, or the files rewritten.

#include <string>
#include <vector>

namespace kinsim::harness {

struct GoldenOptions {
  bool fast = false;  ///< only the fast cases
  bool list = false;
  std::vector<std::string> cases;  ///< only these (empty: all, or all fast ones)
  std::string golden_dir = "golden";
  int threads = 0;
};

/// Recomputes the selected cases and compares each with its file; throws on any difference.
void run_golden_check(const GoldenOptions& options);
/// Recomputes the selected cases and rewrites their files.
void run_golden_update(const GoldenOptions& options);
/// Prints the selected cases.
void run_golden_list(const GoldenOptions& options);

}  // namespace kinsim::harness
