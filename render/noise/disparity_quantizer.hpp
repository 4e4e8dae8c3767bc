#pragma once
/// Disparity quantization: the Kinect refines its matches to 1/8 px, so depth z = f * b / d
/// takes discrete levels spaced z^2 / (8 * f * b) apart (Khoshelham & Elberink 2012: 2.85e-3 *
/// z^2 m), and reports them in whole millimetres (OpenNI, Kinect SDK).

#include <vector>

#include "render/frame/frame.hpp"
#include "render/sensor/noise_config.hpp"
#include "render/noise/noise_math.hpp"

namespace kinsim {

class DisparityQuantizer {
 public:
  explicit DisparityQuantizer(DisparityQuantizationConfig config)
      : config_(config), inv_unit_(config.depth_unit > 0 ? 1 / config.depth_unit : 0) {}

  bool enabled() const { return config_.enabled; }

  /// Depth z (m) snapped to the nearest disparity level for focal * baseline `fb` (px * m; the
  /// matching resolution's, whatever the stream's own), then to depth_unit. NaN where the
  /// disparity rounds to 0 (infinitely far).
  float quantize(float z, double fb) const {
    if (!(z > 0)) return Frame::kInvalid;
    return depth_of_level(noise_math::round_int(lattice(fb) / z), fb);
  }

  /// The reported depth of each disparity level n (in 1/steps px), n < count: quantize() by
  /// table, one division a pixel.
  struct Levels {
    double fb = 0;
    float lattice = 0;
    std::vector<float> depth;
  };
  void build_levels(double fb, Levels& levels) const {
    levels.fb = fb;
    levels.lattice = lattice(fb);
    levels.depth.resize(std::size_t(levels.lattice / kNearest) + 2);
    for (std::size_t n = 0; n < levels.depth.size(); ++n)
      levels.depth[n] = depth_of_level(int(n), fb);
  }
  float quantize(float z, const Levels& levels) const {
    if (!(z > 0)) return Frame::kInvalid;
    const int n = level_of(z, levels.lattice);
    if (n >= 0 && std::size_t(n) < levels.depth.size()) return levels.depth[std::size_t(n)];
    return depth_of_level(n, levels.fb);  // nearer than kNearest
  }

  /// The disparity level (in 1/steps px) nearest to depth z > 0; an index into levels.depth
  /// where it is below levels.depth.size() (`lattice`: levels.lattice).
  static int level_of(float z, float lattice) { return noise_math::round_int(lattice / z); }

  /// Spacing of adjacent disparity levels at depth z (m), to first order: z^2 / (steps * fb).
  double step_at(double z, double fb) const { return z * z / (config_.steps_per_px * fb); }

 private:
  static constexpr float kNearest = 0.05f;  ///< m: the table covers every level beyond

  /// depth * disparity, in m * (1/steps px)
  float lattice(double fb) const { return float(config_.steps_per_px * fb); }

  float depth_of_level(int n, double fb) const {
    if (n < 1) return Frame::kInvalid;
    const double q = double(lattice(fb)) / n;
    if (!(config_.depth_unit > 0)) return float(q);
    return float(noise_math::round_positive(q * inv_unit_) * config_.depth_unit);
  }

  DisparityQuantizationConfig config_;
  double inv_unit_;
};

}  // namespace kinsim
