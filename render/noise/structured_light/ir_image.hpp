#pragma once
/// What the Kinect's IR camera sees: the projector's dots on every surface the projector
/// lights, dimmed by distance and incidence and by the surface's IR reflectance, over ambient
/// IR, blurred by the optics, with the sensor's read and shot noise.

#include <cstdint>
#include <vector>

#include "render/frame/frame.hpp"
#include "render/noise/counter_rng.hpp"
#include "render/noise/structured_light/speckle_pattern.hpp"
#include "render/scene/world.hpp"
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
  /// baseline in matching pixels x m. The sensor's noise is keyed by (rng, pixel), the laser
  /// speckle by (`speckle_keys[instance id]`, pixel): see speckle_keys(). Not thread-safe:
  /// keeps the last frame's speckle (below) between calls.
  void render(const Frame& frame, const std::vector<float>& reflectance,
              const SpecklePattern& pattern, double fb, const CounterRng& rng,
              const std::vector<std::uint64_t>& speckle_keys, int threads,
              std::vector<float>& image) const;

 private:
  void modulate_speckle(const Frame& frame, const std::vector<std::uint64_t>& speckle_keys,
                        int threads, std::vector<float>& image) const;

  IrImageConfig config_;
  /// Each pixel's speckle factor and the key it was drawn with: a row whose keys are all as in
  /// the last frame (nothing in it moved against the camera) keeps its factors, the same
  /// numbers a new draw gives.
  mutable std::vector<std::uint64_t> speckle_key_;
  mutable std::vector<float> speckle_factor_;
};

/// Laser speckle is the interference of the coherent light a rough surface scatters back: set
/// by the surface, the optics and the wavelength (the Kinect's laser is temperature-stabilized),
/// so it stays put while neither the camera nor the surface moves and changes when either does
/// (Goodman 2007, "Speckle Phenomena in Optics"); only the sensor's noise is new in every frame.
/// One stream key per object: a hash of `seed` and of its parts' poses in the camera's frame at
/// `time` for objects that move against the camera (or when the camera moves), one key of the
/// seed alone for everything that never does: `keys[instance id]`, `keys[0]` for no surface.
void speckle_keys(const World& world, const Eigen::Isometry3d& world_from_camera, double time,
                  std::uint64_t seed, std::vector<std::uint64_t>& keys);

/// Per-pixel IR reflectance of a frame: the object's `ir_reflectance` where its scene gives one
/// (`by_instance[instance_id - 1]`, NaN = not given), else the surface colour's luma.
void ir_reflectance(const Frame& frame, const std::vector<float>& by_instance, int threads,
                    std::vector<float>& reflectance);

}  // namespace kinsim
