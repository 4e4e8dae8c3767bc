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
      dropouts_(config.dropout) {
  if (config.model == NoiseConfig::Model::kKinect)
    structured_ = std::make_unique<StructuredLight>(config);
}

void NoiseModel::apply(Frame& frame, const Caster& caster, std::uint64_t seed) const {
  if (!config_.enabled()) return;
  if (structured_) {
    structured_->apply(frame, caster, seed);
    const StructuredLight::Times& t = structured_->last_times();
    times_ = NoiseStageTimes{t.cast, t.shadow, t.ir, t.match};
    return;
  }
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
  distort(frame, matching);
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
  const bool correlated = axial && config_.axial.correlation_px > 1;
  if (correlated) correlate_axial_deviates(frame, matching, rng, threads);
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
    if (correlated) {
      deviate = correlated_.data() + row;
    } else if (axial) {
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

/// The device's disparity error moves each surface before anything else: z' = f b / (f b / z - e).
void NoiseModel::distort(Frame& frame, const MatchingScale& matching) const {
  if (!config_.distortion.enabled || !(config_.distortion.amplitude_px > 0)) return;
  const int W = frame.width(), H = frame.height();
  const int mw = int(std::lround(W * matching.factor)), mh = int(std::lround(H * matching.factor));
  if (!distortion_ || distortion_->field().size() != std::size_t(mw) * std::size_t(mh))
    distortion_ = std::make_unique<DisparityDistortion>(config_.distortion,
                                                        config_.pattern.device_seed, mw, mh);
  const double fb = matching.fb;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const std::size_t i = std::size_t(v) * std::size_t(W) + std::size_t(u);
      const float z = frame.depth[i];
      if (!std::isfinite(z)) continue;
      const double e = distortion_->at(int(u * matching.factor), int(v * matching.factor));
      const double d = fb / z - e;
      const float zd = d > 0 ? float(fb / d) : Frame::kInvalid;
      frame.depth[i] = zd;
      frame.points[i] *= zd / z;
    }
}

/// The axial deviates as a window matcher makes them: each pixel's error is the mean of the
/// white errors over its correlation window, rescaled to unit variance. Neighbours share most
/// of their window, so their errors correlate as a real Kinect's do.
void NoiseModel::correlate_axial_deviates(const Frame& frame, const MatchingScale& matching,
                                          const CounterRng& rng, int threads) const {
  const int W = frame.width(), H = frame.height();
  const int r = std::max(0, int(std::lround(config_.axial.correlation_px / matching.factor)) / 2);
  std::vector<float>& white = white_;
  std::vector<float>& rows = box_rows_;
  white.resize(frame.size()), rows.resize(frame.size());
  parallel_for(std::size_t(H), threads, [&](std::size_t v) {
    thread_local GaussianRow normal;
    normal.fill(rng, v * std::size_t(W), W, NoiseStream::kAxial, /*pairs=*/false);
    std::copy(normal.x_data(), normal.x_data() + W, white.begin() + std::ptrdiff_t(v) * W);
  });
  correlated_.resize(frame.size());
  parallel_for(std::size_t(H), threads, [&](std::size_t v) {
    for (int u = 0; u < W; ++u) {
      float s = 0.f;
      for (int j = std::max(0, u - r); j <= std::min(W - 1, u + r); ++j) s += white[v * W + j];
      rows[v * std::size_t(W) + std::size_t(u)] = s;
    }
  });
  parallel_for(std::size_t(H), threads, [&](std::size_t v) {
    const int v0 = std::max(0, int(v) - r), v1 = std::min(H - 1, int(v) + r);
    for (int u = 0; u < W; ++u) {
      float s = 0.f;
      for (int j = v0; j <= v1; ++j) s += rows[std::size_t(j) * std::size_t(W) + std::size_t(u)];
      const int n = (v1 - v0 + 1) * (std::min(W - 1, u + r) - std::max(0, u - r) + 1);
      correlated_[v * std::size_t(W) + std::size_t(u)] = s / std::sqrt(float(n));
    }
  });
}

}  // namespace kinsim
