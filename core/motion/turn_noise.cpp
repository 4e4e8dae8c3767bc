#include "core/motion/turn_noise.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/numbers.hpp"

namespace kinsim::core {

namespace {

constexpr double kRadiansPerDegree = kPi / 180.0;
constexpr float kBinDeg = 0.25f;
constexpr int kBins = 180;  ///< 0-45 deg; larger turns fall in the last bin

/// The turn's histogram bin: sqrt(2 (1 - cos)) is the angle within 1% up to 25 deg.
int turn_bin(float dot) {
  const float chord = std::sqrt(std::max(0.0f, 2.0f * (1.0f - dot)));
  const float deg = chord * float(180.0 / kPi);
  return std::min(kBins - 1, int(deg * (1.0f / kBinDeg)));
}

/// Histogram of the static turns, per band, over every second pixel of every second row.
struct TurnHistogram {
  std::vector<int> counts = std::vector<int>(std::size_t(TurnNoise::kBands) * kBins, 0);
  std::array<int, TurnNoise::kBands> samples{};

  /// The band's median turn (deg), or -1 with fewer than min_samples samples.
  double median_deg(int band, int min_samples) const {
    const int n = samples[std::size_t(band)];
    if (n < min_samples) return -1.0;
    int seen = 0, bin = 0;
    const int* h = &counts[std::size_t(band) * kBins];
    while (bin < kBins - 1 && 2 * (seen + h[bin]) < n) seen += h[bin++];
    return (bin + 0.5) * kBinDeg;
  }
};

}  // namespace

TurnNoise measure_turn_noise(const Eigen::Vector3f* prev, const Eigen::Vector3f* cur,
                             const Eigen::Vector3f* prev_n, const Eigen::Vector3f* cur_n,
                             const float* prev_c, const float* cur_c, int width, int height,
                             const DepthChangeThreshold::Polynomial& limit, float max_curvature,
                             const TurnNoiseOptions& options) {
  TurnHistogram histogram;
  // About 20000 samples whatever the resolution (every 4th pixel of every 4th row at VGA, every
  // 2nd at QVGA): medians to a bin, at a tenth of the detector's time.
  const int step = std::max(1, int(std::lround(std::sqrt(double(width) * height / 20000.0))));
  for (int v = 0; v < height; v += step)
    for (int u = 0; u < width; u += step) {
      const std::size_t i = std::size_t(v) * std::size_t(width) + std::size_t(u);
      const float zp = prev[i].z(), zc = cur[i].z();
      const float zm = std::max(zp, zc);
      // NaN depths, normals or curvatures fail these comparisons.
      if (!(std::abs(zc - zp) <= limit(zm))) continue;
      if (!(prev_c[i] <= max_curvature && cur_c[i] <= max_curvature)) continue;
      const float dot = prev_n[i].dot(cur_n[i]);
      if (!(dot >= -1.0f)) continue;
      const auto band = std::size_t(TurnNoise::band_of(zm));
      ++histogram.counts[band * kBins + std::size_t(turn_bin(dot))];
      ++histogram.samples[band];
    }
  TurnNoise noise;
  const float fixed = float(std::cos(double(options.min_angle_deg) * kRadiansPerDegree));
  double yardstick = -1.0;  // the smallest median at this band's depth or beyond
  for (int b = TurnNoise::kBands - 1; b >= 0; --b) {
    const double m = histogram.median_deg(b, options.min_samples);
    if (m >= 0 && (yardstick < 0 || m < yardstick)) yardstick = m;
    const double angle = std::min(90.0, double(options.median_factor) * yardstick);
    noise.cos_limit[std::size_t(b)] =
        angle > options.min_angle_deg ? float(std::cos(angle * kRadiansPerDegree)) : fixed;
  }
  return noise;
}

}  // namespace kinsim::core
