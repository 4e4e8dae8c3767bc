#pragma once
/// What PFH and FPFH share: PCL's bin arithmetic (the feature scaled in double, floored and
/// clamped; a NaN feature from a NaN normal lands in bin 0, where PCL's int conversion of NaN,
/// INT_MIN on x86, is clamped) and the query index check.

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>
#include "common/numbers.hpp"

namespace kinsim::core::detail {

/// PCL's d_pi_: 1 / 2π formed in float.
inline constexpr float kInvTwoPi = 1.0f / (2.0f * static_cast<float>(kPi));

inline int clamp_bin(double scaled, int bins) {
  const double f = std::floor(scaled);
  if (!(f >= 0.0)) return 0;
  if (f >= bins) return bins - 1;
  return static_cast<int>(f);
}

/// f1 ∈ [−π, π].
inline int angle_bin(float f1, int bins) {
  return clamp_bin(bins * ((f1 + kPi) * kInvTwoPi), bins);
}

/// f2, f3 ∈ [−1, 1].
inline int cosine_bin(float f, int bins) {
  return clamp_bin(bins * ((f + 1.0) * 0.5), bins);
}

inline void check_query_indices(const std::vector<int>& indices, std::size_t size) {
  for (const int i : indices)
    if (i < 0 || std::size_t(i) >= size)
      throw std::out_of_range("descriptor query index " + std::to_string(i) +
                              " outside the cloud of " + std::to_string(size) + " points");
}

}  // namespace kinsim::core::detail
