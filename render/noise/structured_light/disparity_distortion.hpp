#pragma once
/// A device's low-frequency disparity error field (Herrera, Kannala & Heikkilä 2012; Smisek,
/// Jancosek & Pajdla 2011; Teichman, Miller & Thrun 2013): smooth over tens of pixels, fixed
/// for a device, the same in every frame. Seeded values on a coarse grid, scale_px apart,
/// joined by smoothstep-weighted interpolation and scaled to an RMS of amplitude_px.

#include <cstdint>
#include <vector>

#include "render/sensor/noise_config.hpp"

namespace kinsim {

class DisparityDistortion {
 public:
  /// The field over a width x height matching image of device `device_seed`; zero when
  /// disabled.
  DisparityDistortion(const DisparityDistortionConfig& config, std::uint64_t device_seed, int width,
                      int height);

  /// Disparity error (px) at pixel (u, v); pixels outside the image take the nearest edge's.
  float at(int u, int v) const;
  const std::vector<float>& field() const { return field_; }

 private:
  int width_, height_;
  std::vector<float> field_;
};

}  // namespace kinsim
