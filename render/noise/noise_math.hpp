#pragma once
/// The rounding and the asin the noise stages evaluate per pixel, inline: the x86-64 baseline
/// has no SSE4.1 rounding instructions, so std::round and std::lround are library calls, and
/// asin is needed only to single precision. Accuracy ~1e-7, far below any noise they shape.

#include <cmath>
#include <cstdint>

namespace kinsim::noise_math {

/// Nearest integer of x >= 0, halves rounded up.
inline double round_positive(double x) {
  return double(std::int64_t(x + 0.5));
}

/// floor(x) for |x| < 2^31; 0 for NaN (a select, so loops still vectorize: converting NaN to
/// int is undefined).
inline int floor_int(float x) {
  const float finite = x == x ? x : 0.0f;
  const int i = int(finite);
  return i - (finite < float(i));
}

/// Nearest integer of x for |x| < 2^31, halves rounded up.
inline int round_int(float x) {
  return floor_int(x + 0.5f);
}

/// asin(x) for 0 <= x <= 1/2 by its Taylor series to x^15 (relative error < 2e-7).
inline float asin_series(float x) {
  const float z = x * x;
  return x *
         (1 + z * (1.0f / 6 +
                   z * (3.0f / 40 +
                        z * (5.0f / 112 + z * (35.0f / 1152 +
                                               z * (63.0f / 2816 + z * (231.0f / 13312 +
                                                                        z * (143.0f / 10240))))))));
}

/// asin(x) for x in [0, 1]; above 1/2 through asin x = pi/2 - 2 asin(sqrt((1 - x) / 2)).
/// Both sides are computed and one is selected, so pixel loops that call it vectorize.
inline float asin(float x) {
  const float near_zero = asin_series(x);
  const float near_one = 1.57079633f - 2.0f * asin_series(std::sqrt(0.5f * (1.0f - x)));
  return x <= 0.5f ? near_zero : near_one;
}

}  // namespace kinsim::noise_math
