/// The normal-turn yardstick measured on a pair of frames: the median turn of the static
/// surfaces, band by band, times the factor; bands a moving object fills take the farther
/// bands' figure.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "common/numbers.hpp"
#include "core/motion/turn_noise.hpp"

namespace {

using kinsim::kPi;
using kinsim::core::DepthChangeThreshold;
using kinsim::core::measure_turn_noise;
using kinsim::core::TurnNoise;
using kinsim::core::TurnNoiseOptions;

constexpr int W = 200, H = 100;

struct Pair {
  std::vector<Eigen::Vector3f> prev, cur, prev_n, cur_n;
  std::vector<float> curvature = std::vector<float>(std::size_t(W) * H, 0.0f);
};

/// Rows 0-49 at 1.1 m, rows 50-99 at 3.1 m, every normal turned between the frames by
/// `near_deg` or `far_deg` (about an axis that varies pixel to pixel).
Pair static_pair(double near_deg, double far_deg) {
  Pair p;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> azimuth(0, 2 * kPi);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const float z = v < H / 2 ? 1.1f : 3.1f;
      const double turn = (v < H / 2 ? near_deg : far_deg) * kPi / 180;
      const double a = azimuth(rng);
      p.prev.emplace_back(0.f, 0.f, z);
      p.cur.emplace_back(0.f, 0.f, z);
      p.prev_n.emplace_back(0.f, 0.f, -1.f);
      p.cur_n.emplace_back(float(std::sin(turn) * std::cos(a)), float(std::sin(turn) * std::sin(a)),
                           float(-std::cos(turn)));
    }
  return p;
}

double limit_deg(const TurnNoise& t, float z) {
  return std::acos(double(t.limit_at(z))) * 180 / kPi;
}

TurnNoise measure(const Pair& p, const TurnNoiseOptions& o) {
  return measure_turn_noise(p.prev.data(), p.cur.data(), p.prev_n.data(), p.cur_n.data(),
                            p.curvature.data(), p.curvature.data(), W, H,
                            DepthChangeThreshold{}.polynomial(), 0.12f, o);
}

TEST(TurnNoise, FactorTimesTheMedianStaticTurnAtLeastTheFixedAngle) {
  const TurnNoise t = measure(static_pair(1.0, 5.0), TurnNoiseOptions{8.0f, 3.0f});
  EXPECT_NEAR(limit_deg(t, 1.15f), 8.0, 1e-3);       // 3 x 1 deg is below the fixed 8 deg
  EXPECT_NEAR(limit_deg(t, 3.15f), 15.0, 3 * 0.25);  // 3 x 5 deg, within a histogram bin
  // Factor 0: the fixed angle everywhere.
  const TurnNoise fixed = measure(static_pair(1.0, 5.0), TurnNoiseOptions{8.0f, 0.0f});
  EXPECT_NEAR(limit_deg(fixed, 3.15f), 8.0, 1e-3);
  // Depths with no samples take the fixed angle, or the farther bands' figure.
  EXPECT_NEAR(limit_deg(t, 9.0f), 8.0, 1e-3);
  EXPECT_NEAR(limit_deg(t, 2.0f), 15.0, 3 * 0.25);
  EXPECT_NEAR(limit_deg(t, std::nanf("")), limit_deg(t, 0.0f), 1e-6);
}

TEST(TurnNoise, ABandFullOfTurningSurfaceTakesTheFartherBandsFigure) {
  // Near rows all turn by 13 deg (a rolling object filling its band); far rows, static, by 2.
  const TurnNoise t = measure(static_pair(13.0, 2.0), TurnNoiseOptions{4.0f, 3.0f});
  EXPECT_NEAR(limit_deg(t, 1.15f), 6.0, 3 * 0.25);  // not 39: the band beyond is static
  EXPECT_LT(limit_deg(t, 1.15f), 13.0);
}

TEST(TurnNoise, PixelsWhoseDepthChangedOrCurvatureIsHighAreNotSampled) {
  Pair p = static_pair(6.0, 6.0);
  for (std::size_t i = 0; i < p.cur.size(); ++i) p.cur[i].z() += 0.5f;  // all moved
  EXPECT_NEAR(limit_deg(measure(p, TurnNoiseOptions{8.0f, 3.0f}), 3.15f), 8.0, 1e-3);
  Pair q = static_pair(6.0, 6.0);
  for (float& k : q.curvature) k = 0.5f;
  EXPECT_NEAR(limit_deg(measure(q, TurnNoiseOptions{8.0f, 3.0f}), 3.15f), 8.0, 1e-3);
}

}  // namespace
