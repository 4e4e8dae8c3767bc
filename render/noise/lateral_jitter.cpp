#include "render/noise/lateral_jitter.hpp"

#include <algorithm>
#include <cmath>

#include "common/parallel.hpp"
#include "render/noise/lateral_resample_row.hpp"

namespace kinsim {

void LateralJitter::apply(Frame& frame, const Caster& caster, const CounterRng& rng) const {
  if (!config_.enabled || !(config_.sigma_px > 0)) return;
  const int threads = caster.threads();
  if (config_.method == LateralJitterConfig::Method::kRecast) {
    draw_jitter(frame, rng, threads);
    caster.cast(frame.sensor, frame.world_from_camera, sampled_, &jitter_);
  } else {
    resample(frame, rng, threads);
  }
  // Swapping keeps both buffers allocated: no allocation per frame.
  frame.depth.swap(sampled_.depth);
  frame.points.swap(sampled_.points);
  frame.normals.swap(sampled_.normals);
}

void LateralJitter::draw_jitter(const Frame& frame, const CounterRng& rng, int threads) const {
  const std::size_t W = std::size_t(frame.width());
  const float sigma = float(sigma_px(frame.width()));
  jitter_.resize(frame.size());
  parallel_for(std::size_t(frame.height()), threads, [&](std::size_t v) {
    thread_local GaussianRow normal;
    normal.fill(rng, v * W, int(W), NoiseStream::kLateral);
    for (std::size_t u = 0; u < W; ++u)
      jitter_[v * W + u] = sigma * Eigen::Vector2f(normal.x(int(u)), normal.y(int(u)));
  });
}

/// The sample at (u + du, v + dv) lies on the surface of the nearest pixel centre: its depth is
/// where the jittered ray meets that pixel's tangent plane. Exact for planar surfaces; a depth
/// edge moves in whole pixels, at the midpoint between the pixels on either side. The jitter
/// is the same draw as the recast's.
void LateralJitter::resample(Frame& frame, const CounterRng& rng, int threads) const {
  const SensorModel& s = frame.sensor;
  const int W = s.width, H = s.height;
  sampled_.depth.resize(frame.size());
  sampled_.points.resize(frame.size());
  sampled_.normals.resize(frame.size());
  const float sigma = float(sigma_px(W));
  const float inv_fx = float(1 / s.fx), inv_fy = float(1 / s.fy);
  const float cx = float(s.cx), cy = float(s.cy);
  parallel_for(std::size_t(H), threads, [&](std::size_t v) {
    thread_local GaussianRow normal;
    const std::size_t row = v * std::size_t(W);
    normal.fill(rng, row, W, NoiseStream::kLateral);
    lateral_resample_row(int(v), W, H, sigma, inv_fx, inv_fy, cx, cy, normal.x_data(),
                         normal.y_data(), frame.depth.data(), frame.points.data()->data(),
                         frame.normals.data()->data(), sampled_.depth.data() + row,
                         sampled_.points[row].data(), sampled_.normals[row].data());
  });
}

}  // namespace kinsim
