#pragma once
/// PCL's histograms add the same float increment once per pair (`hist[b] += incr`), so a bin
/// holds the float that `count` additions of `incr` to 0 leave, whatever order the pairs came
/// in. Counting pairs per bin and forming that float afterwards gives PCL's value bit for bit;
/// count · incr would not (the running sum rounds at every step).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace kinsim::core::detail {

/// The running sums of one float increment (`acc = 0; repeat: acc += incr`, round to nearest
/// even), in closed form: while acc stays in a binade [2^(e−1), 2^e) its grid is u = 2^(e−24),
/// and every addition rounds acc + incr to acc + round(incr / u)·u, the same step each time,
/// unless incr / u ends in exactly .5 (rounding to even then alternates) or the sum leaves the
/// binade. The sums are kept as runs of equal steps, one run per binade plus single additions
/// where that does not hold, so any count costs a binary search over a few dozen runs; the
/// first kDense sums, which most bins of a small neighbourhood need, are simply tabulated.
/// For a positive finite increment (a histogram's).
class RepeatedSums {
 public:
  explicit RepeatedSums(float incr = 1.0f) { reset(incr); }

  void reset(float incr) {
    incr_ = incr;
    dense_.assign(1, 0.0f);
    runs_.assign(1, Run{0, 0, 0.0f, 0.0f});
  }

  /// The sum after `count` additions.
  float operator()(std::uint64_t count) {
    if (count < kDense) {
      while (dense_.size() <= count) dense_.push_back(dense_.back() + incr_);
      return dense_[count];
    }
    while (runs_.back().last < count) extend();
    const auto run = std::upper_bound(runs_.begin(), runs_.end(), count,
                                      [](std::uint64_t c, const Run& r) { return c < r.first; }) -
                     1;
    /// Exact in double: fewer than 2^24 steps, each a multiple of the run's grid below 2^e.
    return static_cast<float>(double(run->start) + double(count - run->first) * double(run->step));
  }

 private:
  /// Sums for counts first..last: start + (count − first)·step.
  struct Run {
    std::uint64_t first, last;
    float start, step;
  };

  static float from_bits(std::uint32_t bits) {
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  }

  void extend() {
    const Run& end = runs_.back();
    const std::uint64_t c = end.last;
    const float acc =
        static_cast<float>(double(end.start) + double(c - end.first) * double(end.step));
    const float next = acc + incr_;
    const auto single = [&] { runs_.push_back(Run{c + 1, c + 1, next, 0.0f}); };
    if (!(acc > 0.0f) || !(incr_ > 0.0f)) return single();
    /// acc's binade from its exponent bits: top = 2^e, grid = 2^(e−24).
    std::uint32_t bits;
    std::memcpy(&bits, &acc, 4);
    const std::uint32_t exponent = bits >> 23;
    if (exponent <= 23 || exponent >= 254) return single();
    const float top = from_bits((exponent + 1) << 23);
    const float grid = from_bits((exponent - 23) << 23);
    /// An increment that rounds away entirely never moves the sum again.
    if (next == acc) return runs_.push_back(Run{c + 1, UINT64_MAX, acc, 0.0f});
    const float step = next - acc;  /// exact: both lie in one binade when next < top
    const float q = incr_ / grid;   /// exact: a power-of-two scaling
    if (!(next < top) || q - std::floor(q) == 0.5f) return single();
    /// The steps whose result stays below top; at least 1 since next < top.
    const double room = (double(top) - double(acc)) / double(step);
    const std::uint64_t steps = std::uint64_t(std::ceil(room)) - 1;
    runs_.push_back(Run{c + 1, c + steps, next, step});
  }

  static constexpr std::uint64_t kDense = 64;
  float incr_ = 1.0f;
  std::vector<float> dense_;
  std::vector<Run> runs_;
};

}  // namespace kinsim::core::detail
