#pragma once
/// Stateless random numbers keyed by (seed, frame, pixel, stream): every draw is a hash of its
/// key, so a pixel's noise never depends on which thread computed it, on the order pixels are
/// visited, or on whether another stage ran.

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace kinsim {

/// One independent stream per use, so switching a stage off leaves the others' draws alone.
enum class NoiseStream : std::uint8_t {
  kLateral = 1,
  kAxial = 2,
  kGrazing = 3,
};

/// SplitMix64's finalizer (Steele, Lea & Flood 2014): a bijection on 64 bits whose outputs pass
/// BigCrush for consecutive inputs, the counter-based use here.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class CounterRng {
 public:
  CounterRng(std::uint64_t seed, std::uint64_t frame)
      : key_(splitmix64(splitmix64(seed) ^ (frame * 0xD1B54A32D192ED03ull))) {}

  /// 64 random bits for (pixel, stream).
  std::uint64_t bits(std::uint64_t pixel, NoiseStream stream) const {
    return splitmix64(key_ ^ splitmix64((pixel << 8) | std::uint64_t(stream)));
  }

  /// Uniform in [0, 1).
  float uniform(std::uint64_t pixel, NoiseStream stream) const {
    return float(bits(pixel, stream) >> 40) * 0x1p-24f;
  }

  /// Two independent standard normal deviates (Box-Muller on the two halves of one draw).
  Eigen::Vector2f gaussian2(std::uint64_t pixel, NoiseStream stream) const {
    const std::uint64_t b = bits(pixel, stream);
    const float u1 = (float(b >> 40) + 1.0f) * 0x1p-24f;  // (0, 1]: log stays finite
    const float u2 = float((b >> 8) & 0xFFFFFF) * 0x1p-24f;
    const float r = std::sqrt(-2.0f * std::log(u1));
    const float a = 6.2831853f * u2;
    return {r * std::cos(a), r * std::sin(a)};
  }

  /// One standard normal deviate.
  float gaussian(std::uint64_t pixel, NoiseStream stream) const {
    const std::uint64_t b = bits(pixel, stream);
    const float u1 = (float(b >> 40) + 1.0f) * 0x1p-24f;
    const float u2 = float((b >> 8) & 0xFFFFFF) * 0x1p-24f;
    return std::sqrt(-2.0f * std::log(u1)) * std::cos(6.2831853f * u2);
  }

 private:
  std::uint64_t key_;
};

}  // namespace kinsim
