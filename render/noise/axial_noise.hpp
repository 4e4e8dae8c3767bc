#pragma once
/// Axial noise: Gaussian error along the ray, growing with depth and towards grazing incidence
/// (Nguyen, Izadi & Lovell 2012, "Modeling Kinect sensor noise for improved 3D reconstruction
/// and tracking", 3DIMPVT).

#include "render/frame/frame.hpp"
#include "render/noise/counter_rng.hpp"
#include "render/noise/noise_config.hpp"

namespace kinsim {

class AxialNoise {
 public:
  explicit AxialNoise(AxialNoiseConfig config) : config_(config) {}

  /// sigma_z in m at depth z (m) and incidence theta (rad). theta is held 1 deg short of 90 so
  /// that sigma stays finite on edge-on surfaces (which the grazing dropout removes anyway).
  double sigma(double z, double theta) const;

  /// Adds sigma_z(z, theta) * N(0, 1) to every valid depth; theta from frame.normals and the
  /// sampled hit in frame.points.
  void apply(Frame& frame, const CounterRng& rng, int threads) const;

 private:
  AxialNoiseConfig config_;
};

}  // namespace kinsim
