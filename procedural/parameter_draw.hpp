#pragma once
/// Seeded draws of a generator's parameters. SplitMix64 (Steele, Lea & Flood 2014) on a key of
/// (generator name, seed): the same instance comes out on every platform and standard library,
/// which std:: distributions do not promise, and `chair --seed 3` is unrelated to `table
/// --seed 3`.

#include <cstdint>
#include <string_view>
#include <vector>

namespace kinsim::procedural {

class ParameterDraw {
 public:
  ParameterDraw(std::string_view generator, std::uint64_t seed);

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [lo, hi], both included.
  int integer(int lo, int hi);
  /// True with probability p.
  bool chance(double p);
  /// One of `options`, equally likely.
  template <typename T>
  const T& pick(const std::vector<T>& options) {
    return options[static_cast<std::size_t>(integer(0, static_cast<int>(options.size()) - 1))];
  }

 private:
  std::uint64_t next();
  std::uint64_t state_;
};

}  // namespace kinsim::procedural
