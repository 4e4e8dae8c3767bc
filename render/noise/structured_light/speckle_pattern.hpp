#pragma once
/// The Kinect's projected dot pattern as the IR camera would image it on a plane facing the
/// projector: a seeded pseudo-random dot field in 3x3 tiles, each tile with a brighter
/// registration dot at its centre, every dot a Gaussian spot.
///
/// The projector sits on the camera's x axis with the same orientation and focal length, so a
/// surface point seen at camera pixel (u, v) at depth z receives the pattern's column
/// u - f b / z of row v: rows line up and only columns shift. The pattern is therefore kept at
/// integer rows and sampled continuously along them.

#include <cstdint>
#include <vector>

#include "render/sensor/noise_config.hpp"

namespace kinsim {

class SpecklePattern {
 public:
  /// A pattern covering projector columns [first_column, first_column + columns) and rows
  /// [0, rows) in matching pixels; the same config always gives the same pattern.
  SpecklePattern(const SpecklePatternConfig& config, int first_column, int columns, int rows);

  /// Irradiance (1 = a dot's peak) at projector column u (continuous) of row v; 0 outside.
  float at(float u, int v) const {
    const float x = (u - float(first_column_)) * kOversampling;
    if (!(x >= 0.f) || v < 0 || v >= rows_) return 0.f;
    const int i = int(x);
    if (i + 1 >= row_samples_) return 0.f;
    const float t = x - float(i);
    const float* row = samples_.data() + std::size_t(v) * std::size_t(row_samples_);
    return row[i] + t * (row[i + 1] - row[i]);
  }

  /// The samples of row v (0 <= v < rows()), kOversampling per projector pixel from
  /// first_column(): what at() interpolates, for loops that sample a whole row.
  const float* row(int v) const {
    return samples_.data() + std::size_t(v) * std::size_t(row_samples_);
  }
  int first_column() const { return first_column_; }
  int rows() const { return rows_; }
  int row_samples() const { return row_samples_; }

  /// Samples per projector pixel along a row: linear interpolation between samples a quarter
  /// pixel apart is within 1% of the Gaussian spots' exact profile.
  static constexpr int kOversampling = 4;

 private:
  void splat(double x, double y, double amplitude, double sigma);

  int first_column_, rows_, row_samples_;
  std::vector<float> samples_;  ///< rows x row_samples_
};

}  // namespace kinsim
