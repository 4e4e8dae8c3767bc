/// RepeatedSums against the loop it stands for, `acc += incr` in float, for the increments PCL's
/// PFH and SPFH use, for increments whose grid steps end in exactly .5 (where rounding to even
/// alternates), and for counts asked in any order.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "core/features/repeated_sum.hpp"

namespace {

using kinsim::core::detail::RepeatedSums;

std::uint32_t bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

/// Every count up to `counts` against the running float sum, bit for bit.
void expect_running_sums(float incr, std::uint64_t counts) {
  RepeatedSums sums(incr);
  float acc = 0.0f;
  for (std::uint64_t c = 0; c <= counts; ++c) {
    ASSERT_EQ(bits(sums(c)), bits(acc)) << "incr " << incr << " count " << c;
    acc += incr;
  }
}

TEST(RepeatedSums, EqualsTheFloatLoopForSpfhIncrements) {
  /// 100 / (k − 1) for neighbourhoods of k points, every count a bin can hold.
  for (int k = 2; k < 3000; k += (k < 100 ? 1 : 37))
    expect_running_sums(100.0f / static_cast<float>(k - 1), std::uint64_t(k - 1));
}

TEST(RepeatedSums, EqualsTheFloatLoopForPfhIncrements) {
  for (const std::size_t n : {2, 3, 17, 64, 315, 1000, 1691}) {
    const float incr = 100.0f / static_cast<float>(n * (n - 1) / 2);
    expect_running_sums(incr, std::min<std::uint64_t>(n * (n - 1) / 2, 600000));
  }
}

TEST(RepeatedSums, EqualsTheFloatLoopWhereRoundingTies) {
  /// Increments with few mantissa bits: their steps fall exactly halfway between grid points
  /// in some binades, and the sum alternates between rounding up and down.
  for (const float incr : {0.75f, 1.5f, 3.0f, 0.375f, 1.25f, 5.0f, 7.0f, 0.1f, 1.0f / 3.0f,
                           std::ldexp(3.0f, -20), std::ldexp(5.0f, -22), std::ldexp(1.0f, -24)})
    expect_running_sums(incr, 300000);
}

TEST(RepeatedSums, AnswersCountsInAnyOrder) {
  const float incr = 100.0f / 4095.0f;
  std::vector<float> running(40000);
  float acc = 0.0f;
  for (float& r : running) r = acc, acc += incr;
  RepeatedSums sums(incr);
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::size_t> pick(0, running.size() - 1);
  for (int k = 0; k < 5000; ++k) {
    const std::size_t c = pick(rng);
    ASSERT_EQ(bits(sums(c)), bits(running[c])) << c;
  }
  sums.reset(incr * 3.0f);
  acc = 0.0f;
  for (std::uint64_t c = 0; c < 1000; ++c, acc += incr * 3.0f) ASSERT_EQ(bits(sums(c)), bits(acc));
}

TEST(RepeatedSums, StopsGrowingWhereTheIncrementFallsBelowHalfTheGrid) {
  /// 1.0f keeps adding until 2^24, where 2^24 + 1 rounds back to 2^24.
  RepeatedSums sums(1.0f);
  EXPECT_EQ(sums(16777216), 16777216.0f);
  EXPECT_EQ(sums(16777300), 16777216.0f);
  EXPECT_EQ(sums(1000), 1000.0f);
}

}  // namespace
