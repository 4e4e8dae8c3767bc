#pragma once
/// What the Kinect's IR camera sees: the projector's dots on every surface the projector
/// lights, dimmed by distance and incidence and by the surface's IR reflectance, over ambient
/// IR, blurred by the optics, with the sensor's read and shot noise.

#include <cstdint>
#include <vector>

#include "render/frame/frame.hpp"
#include "render/noise/counter_rng.hpp"
#include "render/noise/structured_light/speckle_pattern.hpp"
#include "render/sensor/noise_config.hpp"

namespace kinsim {

/// Separable Gaussian blur of a width x height image in place (sigma in px; <= 0 is a no-op).
/// Borders repeat the edge pixel. Deterministic: every output is one fixed sum.
void gaussian_blur(std::vector<float>& image, int width, int height, double sigma, int threads);

class IrImage {
 public:
  explicit IrImage(IrImageConfig config) : config_(config) {}

  /// Renders the IR image of `frame` (matching resolution; depth already without the pixels
  /// the projector cannot light, points and normals the clean hits) into `image`.
  /// `reflectance[i]` is pixel i's IR reflectance in [0, 1]; `fb` is focal length times
  /// baseline in matching pixels x m. Noise is keyed by (rng, pixel).
  void render(const Frame& frame, const std::vector<float>& reflectance,
              const SpecklePattern& pattern, double fb, const CounterRng& rng, int threads,
              std::vector<float>& image) const;

 private:
  IrImageConfig config_;
};

/// Per-pixel IR reflectance of a frame: the object's `ir_reflectance` where its scene gives one
/// (`by_instance[instance_id - 1]`, NaN = not given), else the surface colour's luma.
void ir_reflectance(const Frame& frame, const std::vector<float>& by_instance,
                    std::vector<float>& reflectance);

}  // namespace kinsim
