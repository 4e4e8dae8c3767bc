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
  kInfrared = 4,    ///< the IR camera's sensor noise (`kinect`)
  kCorrelated = 5,  ///< the deviates a window averages (`kinect-fast`)
  kSpeckle = 6,     ///< laser speckle on the lit surfaces (`kinect`)
};                  // below CounterRng::kStreams

/// SplitMix64's output mix (Steele, Lea & Flood 2014, "Fast splittable pseudorandom number
/// generators"): a bijection on 64 bits with full avalanche, used here as a counter-based
/// generator on packed keys.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class CounterRng {
 public:
  /// Each stream of each frame of each seed gets its own SplitMix64 sequence; a pixel's draw is
  /// that sequence's element at the pixel's index.
  CounterRng(std::uint64_t seed, std::uint64_t frame) {
    const std::uint64_t key = splitmix64(splitmix64(seed) ^ (frame * 0xD1B54A32D192ED03ull));
    for (std::uint64_t s = 0; s < kStreams; ++s) stream_key_[s] = splitmix64(key ^ (s << 56));
  }

  /// 64 random bits for (pixel, stream).
  std::uint64_t bits(std::uint64_t pixel, NoiseStream stream) const {
    return splitmix64(stream_key(stream) + pixel * 0x9E3779B97F4A7C15ull);
  }

  /// The key of a stream's sequence: bits(pixel, stream) is
  /// splitmix64(stream_key(stream) + pixel * 0x9E3779B97F4A7C15).
  std::uint64_t stream_key(NoiseStream stream) const { return stream_key_[std::size_t(stream)]; }

  /// Uniform in [0, 1).
  float uniform(std::uint64_t pixel, NoiseStream stream) const {
    return float(bits(pixel, stream) >> 40) * 0x1p-24f;
  }

 private:
  static constexpr std::uint64_t kStreams = 7;
  std::uint64_t stream_key_[kStreams];
};

/// Standard normal pairs for a run of consecutive pixels of one stream — a row — by
/// Box-Muller on the run's uniforms through Eigen's SIMD log, sin and cos: several times faster
/// than pixel by pixel. A pixel's values depend on its key and on its position in the run
/// (SIMD body or scalar tail), so runs are always whole rows, as they are for any thread count.
/// Box-Muller's uniforms of `count` consecutive pixels of one stream (key: stream_key()),
/// from bits(first_pixel + k): u1[k] in (0, 1] from the top 24 bits, u2[k] = 2 pi times a
/// uniform in [0, 1) from bits 8-31. A loop over whole rows that vectorizes (counter_rng.cpp).
void box_muller_uniforms(std::uint64_t stream_key, std::uint64_t first_pixel, int count, float* u1,
                         float* u2);
/// The same with a key of its own for each pixel: u1[k], u2[k] from
/// splitmix64(keys[k] + (first_pixel + k) * 0x9E3779B97F4A7C15), as bits() gives them.
void box_muller_uniforms(const std::uint64_t* keys, std::uint64_t first_pixel, int count, float* u1,
                         float* u2);

class GaussianRow {
 public:
  /// `pairs` false: only x() is wanted, and y() is left stale.
  void fill(const CounterRng& rng, std::uint64_t first_pixel, int count, NoiseStream stream,
            bool pairs = true) {
    u1_.resize(count), u2_.resize(count);
    box_muller_uniforms(rng.stream_key(stream), first_pixel, count, u1_.data(), u2_.data());
    radius_ = (-2.0f * u1_.log()).sqrt();
    x_ = radius_ * u2_.cos();
    if (pairs) y_ = radius_ * u2_.sin();
  }
  /// Normal deviates of `count` pixels each drawn from its own key (`keys[k]`, a stream key).
  void fill(const std::uint64_t* keys, std::uint64_t first_pixel, int count) {
    u1_.resize(count), u2_.resize(count);
    box_muller_uniforms(keys, first_pixel, count, u1_.data(), u2_.data());
    radius_ = (-2.0f * u1_.log()).sqrt();
    x_ = radius_ * u2_.cos();
  }
  float x(int k) const { return x_[k]; }
  const float* x_data() const { return x_.data(); }
  const float* y_data() const { return y_.data(); }
  float y(int k) const { return y_[k]; }

 private:
  Eigen::ArrayXf u1_, u2_, radius_, x_, y_;
};

}  // namespace kinsim
