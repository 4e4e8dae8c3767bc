#include "render/noise/counter_rng.hpp"

#include "common/simd.hpp"

namespace kinsim {

namespace {

/// Box-Muller's two uniforms from 64 random bits. The values are exact whatever the vector
/// width: integer arithmetic, conversions of 24-bit integers, and one product rounded once.
/// Through int32: x86 has no vector conversion from unsigned 64-bit integers before AVX-512DQ.
inline void uniform_pair(std::uint64_t b, float& u1, float& u2) {
  u1 = (float(std::int32_t(b >> 40)) + 1.0f) * 0x1p-24f;  // (0, 1]: log stays finite
  u2 = float(std::int32_t((b >> 8) & 0xFFFFFF)) * (0x1p-24f * 6.2831853f);
}

constexpr std::uint64_t kPixelStep = 0x9E3779B97F4A7C15ull;

}  // namespace

KINSIM_SIMD_CLONES
void box_muller_uniforms(std::uint64_t stream_key, std::uint64_t first_pixel, int count,
                         float* __restrict u1, float* __restrict u2) {
  for (int k = 0; k < count; ++k)
    uniform_pair(splitmix64(stream_key + (first_pixel + std::uint64_t(k)) * kPixelStep), u1[k],
                 u2[k]);
}

KINSIM_SIMD_CLONES
void box_muller_uniforms(const std::uint64_t* __restrict keys, std::uint64_t first_pixel, int count,
                         float* __restrict u1, float* __restrict u2) {
  for (int k = 0; k < count; ++k)
    uniform_pair(splitmix64(keys[k] + (first_pixel + std::uint64_t(k)) * kPixelStep), u1[k], u2[k]);
}

}  // namespace kinsim
