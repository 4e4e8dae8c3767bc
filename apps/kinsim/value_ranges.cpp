#include "apps/kinsim/value_ranges.hpp"

#include "common/numbers.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

namespace kinsim::cli {
namespace {

struct ValueRange {
  const char* option;
  double lo, hi;
};

/// Radii are capped where a VGA frame's neighbourhoods stop being local: at 0.5 m a query's
/// neighbours are a large part of the frame and the run takes hours. docs/reliability.md lists
/// these.
constexpr ValueRange kRanges[] = {
    {"--threads", 0, 1024},
    {"--frames", 1, 1e6},
    {"--radius", 1e-4, 0.5},
    {"--radii", 1e-4, 0.5},
    {"--normal-radius", 1e-4, 0.5},
    {"--cluster-tolerance", 1e-4, 1.0},
    {"--angle-threshold", 0, kPi},
    {"--curvature-threshold", 0, 1},
    {"--min-points", 1, 1e9},
    {"--min-cluster", 1, 1e9},
    {"--sample", 1, 1e8},
    {"--k", 1, 1e5},
    {"--shard", 0, 1e6},
    {"--num-shards", 1, 1e6},
    {"--rounds", 1, 100},
    {"--devices", 1, 64},
    {"--folds", 2, 100},
    {"--novelty-quantile", 0.5, 1},
    {"--sigma-factor", 0, 1e3},
    {"--step-factor", 0, 1e3},
    {"--fb", 1e-3, 1e4},
    {"--angle", 0, 180},
    {"--turn-factor", 0, 100},
    {"--max-curvature", 0, 1},
    {"--baseline", 1e-4, 10},
    {"--shadow-margin", 0, 1000},
    {"--search", 0, 64},
    {"--min-neighbours", 0, 1000},
    {"--min-region", 0, 1e7},
    {"--min-depth-share", 0, 1},
    {"--normal-window", 1, 64},
    {"--extent-weight", 0, 1e6},
    {"--profile-share-weight", 0, 1e6},
    {"--profile-width-weight", 0, 1e6},
};

std::string number_text(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

CLI::Validator number_in(double lo, double hi) {
  const std::string range = number_text(lo) + ".." + number_text(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (ec != std::errc() || ptr != end) return "'" + text + "' is not a number";
        if (!(v >= lo && v <= hi)) return text + " is outside " + range;
        return "";
      },
      "in " + range);
}

void add_value_ranges(CLI::App& app) {
  for (CLI::App* command : app.get_subcommands({})) {
    for (const ValueRange& r : kRanges) {
      if (CLI::Option* o = command->get_option_no_throw(r.option)) o->check(number_in(r.lo, r.hi));
    }
    add_value_ranges(*command);
  }
}

}  // namespace kinsim::cli
