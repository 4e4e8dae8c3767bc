#include "render/noise/structured_light/speckle_pattern.hpp"

#include <algorithm>
#include <cmath>

#include "render/noise/counter_rng.hpp"

namespace kinsim {

namespace {

/// Uniform in [0, 1) from one 64-bit hash.
double unit(std::uint64_t bits) {
  return double(bits >> 11) * 0x1p-53;
}

}  // namespace

SpecklePattern::SpecklePattern(const SpecklePatternConfig& config, int first_column, int columns,
                               int rows)
    : first_column_(first_column),
      rows_(rows),
      row_samples_(columns * kOversampling + 1),
      samples_(std::size_t(rows) * std::size_t(row_samples_), 0.f) {
  // 3x3 tiles over the projector's field of view; the pattern beyond it (for near surfaces
  // the camera sees columns left of 0) continues the outer tiles.
  const double tile_w = std::max(1.0, (columns + first_column) / 3.0);
  const double tile_h = std::max(1.0, rows / 3.0);
  const std::uint64_t device = splitmix64(config.device_seed ^ 0x5eed5eed5eed5eedull);
  // One candidate dot per projector pixel cell, kept with probability dot_density, at a
  // uniform position inside its cell: a Poisson-like field with no two dots in one cell.
  for (int y = 0; y < rows; ++y) {
    for (int x = first_column; x < first_column + columns; ++x) {
      const std::uint64_t cell = splitmix64(device + std::uint64_t(std::int64_t(y) * 65536 + x));
      if (unit(cell) >= config.dot_density) continue;
      const double dx = unit(splitmix64(cell ^ 1)), dy = unit(splitmix64(cell ^ 2));
      // Dots differ in brightness (the diffractive element's orders are not uniform).
      const double amplitude = 0.6 + 0.4 * unit(splitmix64(cell ^ 3));
      splat(x + dx, y + dy, amplitude, config.dot_sigma_px);
    }
  }
  for (int ty = 0; ty < 3; ++ty)
    for (int tx = 0; tx < 3; ++tx)
      splat((tx + 0.5) * tile_w, (ty + 0.5) * tile_h, config.registration_gain,
            config.dot_sigma_px * 1.5);
}

/// Adds a Gaussian spot centred at projector position (x, y) to the rows it reaches.
void SpecklePattern::splat(double x, double y, double amplitude, double sigma) {
  const double reach = 3.0 * sigma;
  const int v0 = std::max(0, int(std::ceil(y - reach))), v1 = std::min(rows_ - 1, int(y + reach));
  const double s0 = (x - reach - first_column_) * kOversampling;
  const int i0 = std::max(0, int(std::ceil(s0)));
  const int i1 = std::min(row_samples_ - 1, int((x + reach - first_column_) * kOversampling));
  const double inv = 1.0 / (2 * sigma * sigma);
  for (int v = v0; v <= v1; ++v) {
    const double gy = amplitude * std::exp(-(v - y) * (v - y) * inv);
    float* row = samples_.data() + std::size_t(v) * std::size_t(row_samples_);
    for (int i = i0; i <= i1; ++i) {
      const double u = first_column_ + double(i) / kOversampling;
      row[i] += float(gy * std::exp(-(u - x) * (u - x) * inv));
    }
  }
}

}  // namespace kinsim
