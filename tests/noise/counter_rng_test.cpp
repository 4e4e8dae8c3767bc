/// The counter-based generator and the polynomial maths behind it.

#include <gtest/gtest.h>

#include <cmath>

#include "render/noise/counter_rng.hpp"
#include "render/noise/noise_math.hpp"

namespace kinsim {
namespace {

TEST(CounterRng, SameKeySameDrawOtherKeyOtherDraw) {
  const CounterRng a(7, 3), b(7, 3), other_frame(7, 4), other_seed(8, 3);
  EXPECT_EQ(a.bits(12345, NoiseStream::kAxial), b.bits(12345, NoiseStream::kAxial));
  EXPECT_NE(a.bits(12345, NoiseStream::kAxial), a.bits(12345, NoiseStream::kLateral));
  EXPECT_NE(a.bits(12345, NoiseStream::kAxial), a.bits(12346, NoiseStream::kAxial));
  EXPECT_NE(a.bits(12345, NoiseStream::kAxial), other_frame.bits(12345, NoiseStream::kAxial));
  EXPECT_NE(a.bits(12345, NoiseStream::kAxial), other_seed.bits(12345, NoiseStream::kAxial));
}

TEST(CounterRng, UniformAndGaussianMoments) {
  const CounterRng rng(1, 0);
  const int rows = 3125, width = 640;  // 2e6 pairs
  double u1 = 0, g1 = 0, g2 = 0, g4 = 0, corr = 0, tail = 0;
  GaussianRow row;
  for (int v = 0; v < rows; ++v) {
    row.fill(rng, std::uint64_t(v) * width, width, NoiseStream::kLateral);
    for (int k = 0; k < width; ++k) {
      const std::uint64_t i = std::uint64_t(v) * width + std::uint64_t(k);
      const float u = rng.uniform(i, NoiseStream::kGrazing);
      ASSERT_GE(u, 0.0f);
      ASSERT_LT(u, 1.0f);
      u1 += u;
      for (const double g : {double(row.x(k)), double(row.y(k))}) {
        g1 += g, g2 += g * g, g4 += g * g * g * g;
        tail += std::abs(g) > 3;
      }
      corr += double(row.x(k)) * row.y(k);
    }
  }
  const double n = double(rows) * width, m = 2 * n;
  EXPECT_NEAR(u1 / n, 0.5, 1e-3);
  EXPECT_NEAR(g1 / m, 0.0, 3e-3);
  EXPECT_NEAR(g2 / m, 1.0, 3e-3);
  EXPECT_NEAR(g4 / m, 3.0, 0.03);         // kurtosis of a normal
  EXPECT_NEAR(tail / m, 0.0027, 0.0002);  // P(|x| > 3 sigma)
  EXPECT_NEAR(corr / n, 0.0, 3e-3);       // the two halves are independent
}

TEST(CounterRng, ARowsDrawsDependOnlyOnItsPixels) {
  const CounterRng rng(5, 2);
  GaussianRow a, b;
  a.fill(rng, 6400, 640, NoiseStream::kAxial);
  b.fill(rng, 6400, 640, NoiseStream::kAxial);
  for (int k = 0; k < 640; ++k) ASSERT_EQ(a.x(k), b.x(k));
  b.fill(rng, 6400, 640, NoiseStream::kLateral);
  int same = 0;
  for (int k = 0; k < 640; ++k) same += a.x(k) == b.x(k);
  EXPECT_LT(same, 3);
}

TEST(NoiseMath, AsinAndRoundingMatchLibm) {
  for (int i = 0; i <= 1000; ++i) {
    const float t = i / 1000.0f;
    EXPECT_NEAR(noise_math::asin(t), std::asin(double(t)), 1e-6);
  }
  EXPECT_EQ(noise_math::round_int(2.5f), 3);
  EXPECT_EQ(noise_math::round_int(-2.5f), -2);
  EXPECT_EQ(noise_math::round_int(-2.6f), -3);
  EXPECT_EQ(noise_math::floor_int(-0.5f), -1);
  EXPECT_EQ(noise_math::round_positive(7.49), 7.0);
  EXPECT_EQ(noise_math::round_positive(7.5), 8.0);
}

}  // namespace
}  // namespace kinsim
