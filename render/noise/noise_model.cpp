#include "render/noise/noise_model.hpp"

#include <cmath>

#include "common/parallel.hpp"
#include "common/stopwatch.hpp"
#include "render/noise/counter_rng.hpp"
#include "render/noise/pixel_stages.hpp"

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
  Stopwatch clock;
  auto lap = [&clock] {
    const double ms = clock.millis();
    clock.restart();
    return ms;
  };
  lateral_.apply(frame, caster, rng);
  times_.lateral = lap();
  shadow_.apply(frame, caster);
  times_.shadow = lap();
  // 5 (window part). The correlation window sees the geometry, not the depth noise, so it is
  // prepared now; the window test and the per-pixel stages 3-5 then run in one pass.
  dropouts_.prepare_window_test(frame, matching, threads);
  times_.window = lap();
  per_pixel_stages(frame, matching, rng, threads);
  times_.per_pixel = lap();
}

/// Axial noise, quantization and the per-pixel dropouts (window, grazing, range) in one pass,
/// then points = ray(u, v) * depth so the organized cloud stays a pinhole image, and normals NaN
/// where there is no return. Each stage's draw is keyed by its own stream, so the fused pass
/// gives exactly what separate passes would. Rows go through PixelStages' vectorized loops;
/// the few pixels they flag take the stages' scalar path.
void NoiseModel::per_pixel_stages(Frame& frame, const MatchingScale& matching,
                                  const CounterRng& rng, int threads) const {
  rays_.build(frame.sensor);
  const std::size_t W = std::size_t(frame.width());
  const bool axial = axial_.enabled(), quantize = quantizer_.enabled();
  if (quantize && levels_.fb != matching.fb) quantizer_.build_levels(matching.fb, levels_);
  const bool dropouts = dropouts_.enabled();
  PixelStages stages{axial_, axial, quantize, &levels_, dropouts, 0, false, 0, 0};
  stages.grazing_from = dropouts_.grazing_from();
  stages.range_on = dropouts_.range_test();
  stages.min_range = float(frame.sensor.min_range);
  stages.max_range = float(frame.sensor.max_range);
  // Raw pointers: stores through them would otherwise make the compiler reload every vector's
  // data pointer after each store.
  float* const depth = frame.depth.data();
  Eigen::Vector3f* const points = frame.points.data();
  Eigen::Vector3f* const normals = frame.normals.data();
  const float* const ray_x = rays_.x.data();
  const float* const ray_y = rays_.y.data();
  parallel_for(std::size_t(frame.height()), threads, [&](std::size_t v) {
    thread_local GaussianRow normal;
    thread_local std::vector<float> zeros, z;
    thread_local std::vector<std::uint8_t> window_failed, scalar;
    window_failed.resize(W), scalar.resize(W), z.resize(W);
    const std::size_t row = v * W;
    const float* deviate;
    if (axial) {
      normal.fill(rng, row, int(W), NoiseStream::kAxial, /*pairs=*/false);
      deviate = normal.x_data();
    } else {
      zeros.assign(W, 0.f);
      deviate = zeros.data();
    }
    if (dropouts)
      dropouts_.window_failures_in_row(int(v), window_failed.data());
    else
      std::fill(window_failed.begin(), window_failed.end(), std::uint8_t(0));
    stages.noisy_depth(int(W), depth + row, points + row, normals + row, deviate, z.data(),
                       scalar.data());
    for (std::size_t u = 0; u < W; ++u) {
      if (!scalar[u]) continue;
      const std::size_t i = row + u;
      const float cos_theta = cos_incidence(normals[i], points[i]);
      float zu = depth[i];
      if (axial) zu = axial_.perturb(zu, cos_theta, deviate[u]);
      if (quantize) zu = quantizer_.quantize(zu, levels_);
      if (dropouts && dropouts_.grazing_lost(cos_theta, rng, i)) zu = Frame::kInvalid;
      z[u] = zu;
    }
    stages.report(int(W), z.data(), window_failed.data(), ray_x, ray_y[v], depth + row,
                  points + row, normals + row);
  });
}

}  // namespace kinsim
