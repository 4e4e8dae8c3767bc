#pragma once
/// The per-pixel stages (axial noise, disparity quantization, the dropouts a pixel decides on
/// its own) and the final points, one image row at a time, as branch-free loops over arrays
/// that the compiler vectorizes. The arithmetic is the stages' own inline functions, so every
/// pixel gets the bits the scalar stages give it. Pixels the vector path does not decide —
/// grazing candidates, which draw a random number, and depths nearer than the level table —
/// are flagged for the caller to run through the stages one by one.

#include <cstdint>

#include <Eigen/Core>

#include "render/noise/axial_noise.hpp"
#include "render/noise/disparity_quantizer.hpp"

namespace kinsim {

struct PixelStages {
  AxialNoise axial;
  bool axial_on = false;
  bool quantize_on = false;
  const DisparityQuantizer::Levels* levels = nullptr;  ///< with quantize_on
  bool dropouts_on = false;
  float grazing_from = -1;  ///< cos theta below which a pixel may be lost to grazing incidence
  bool range_on = false;
  float min_range = 0, max_range = 0;

  /// z[u]: the depth of valid pixel u after axial noise (`deviate`: its standard normal draw)
  /// and quantization; scalar[u] = 1 where the caller must decide the pixel itself.
  void noisy_depth(int width, const float* depth, const Eigen::Vector3f* points,
                   const Eigen::Vector3f* normals, const float* deviate, float* z,
                   std::uint8_t* scalar) const;

  /// Writes the row: depth = z unless the window test failed (`failed`) or z is out of range,
  /// points = (ray_x[u], ray_y, 1) * depth, and NaN points and normals where there is no
  /// return. Pixels without a return on entry keep their depth.
  void report(int width, const float* z, const std::uint8_t* failed, const float* ray_x,
              float ray_y, float* depth, Eigen::Vector3f* points, Eigen::Vector3f* normals) const;
};

}  // namespace kinsim
