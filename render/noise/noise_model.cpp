#include "render/noise/noise_model.hpp"

#include <cmath>

#include "common/parallel.hpp"
#include "render/noise/counter_rng.hpp"

namespace kinsim {

NoiseModel::NoiseModel(NoiseConfig config)
    : config_(config),
      lateral_(config.lateral, config.matching_width),
      shadow_(config.shadow),
      axial_(config.axial),
      quantizer_(config.quantization),
      dropouts_(config.dropout) {}

void NoiseModel::apply(Frame& frame, const Caster& caster, std::uint64_t seed) const {
  if (!config_.enabled()) return;
  const int threads = caster.threads();
  const CounterRng rng(seed, std::uint64_t(frame.index));
  const MatchingScale matching = MatchingScale::of(frame.sensor, config_.matching_width);
  // 1-2. Shadows are tested on the jittered hit: the pattern the camera sees at a pixel is the
  // one the projector put on the point that pixel samples.
  lateral_.apply(frame, caster, rng);
  shadow_.apply(frame, caster);
  // 5 (window part). The correlation window sees the geometry, not the depth noise, so it is
  // prepared now; the window test and the per-pixel stages 3-5 then run in one pass.
  dropouts_.prepare_window_test(frame, matching, threads);
  per_pixel_stages(frame, matching, rng, threads);
}

/// Axial noise, quantization and the per-pixel dropouts (window, grazing, range) in one pass,
/// then points = ray(u, v) * depth so the organized cloud stays a pinhole image, and normals NaN
/// where there is no return. Each stage's draw is keyed by its own stream, so the fused pass
/// gives exactly what separate passes would.
void NoiseModel::per_pixel_stages(Frame& frame, const MatchingScale& matching,
                                  const CounterRng& rng, int threads) const {
  rays_.build(frame.sensor);
  const std::size_t W = std::size_t(frame.width());
  const Eigen::Vector3f nan3 = Eigen::Vector3f::Constant(Frame::kInvalid);
  const bool axial = axial_.enabled(), quantize = quantizer_.enabled();
  if (quantize && levels_.fb != matching.fb) quantizer_.build_levels(matching.fb, levels_);
  const bool dropouts = dropouts_.enabled();
  // Raw pointers: stores through them would otherwise make the compiler reload every vector's
  // data pointer after each store.
  float* const depth = frame.depth.data();
  Eigen::Vector3f* const points = frame.points.data();
  Eigen::Vector3f* const normals = frame.normals.data();
  const float* const ray_x = rays_.x.data();
  const float* const ray_y = rays_.y.data();
  parallel_for(std::size_t(frame.height()), threads, [&](std::size_t v) {
    thread_local GaussianRow normal;
    thread_local std::vector<std::uint8_t> window_failed;
    if (axial) normal.fill(rng, v * W, int(W), NoiseStream::kAxial, /*pairs=*/false);
    window_failed.resize(W);
    if (dropouts) dropouts_.window_failures_in_row(int(v), window_failed.data());
    const std::uint8_t* const failed = window_failed.data();
    for (std::size_t u = 0; u < W; ++u) {
      const std::size_t i = v * W + u;
      float z = depth[i];
      if (std::isfinite(z)) {
        const float cos_theta = cos_incidence(normals[i], points[i]);
        if (axial) z = axial_.perturb(z, cos_theta, normal.x(int(u)));
        if (quantize) z = quantizer_.quantize(z, levels_);
        if (dropouts && (failed[u] || dropouts_.grazing_lost(cos_theta, rng, i) ||
                         dropouts_.out_of_range(z, frame.sensor)))
          z = Frame::kInvalid;
      }
      depth[i] = z;
      if (std::isfinite(z)) {
        points[i] = Eigen::Vector3f(ray_x[u], ray_y[v], 1.0f) * z;
      } else {
        points[i] = normals[i] = nan3;
      }
    }
  });
}

}  // namespace kinsim
