#include "render/noise/lateral_jitter.hpp"

#include <algorithm>
#include <cmath>

#include "common/parallel.hpp"
#include "render/noise/noise_math.hpp"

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
  const Eigen::Vector3f nan3 = Eigen::Vector3f::Constant(Frame::kInvalid);
  parallel_for(std::size_t(H), threads, [&](std::size_t v) {
    thread_local GaussianRow normal;
    normal.fill(rng, v * std::size_t(W), W, NoiseStream::kLateral);
    for (int u = 0; u < W; ++u) {
      const std::size_t i = v * std::size_t(W) + std::size_t(u);
      const float su = float(u) + sigma * normal.x(u), sv = float(v) + sigma * normal.y(u);
      const int qu = std::clamp(noise_math::round_int(su), 0, W - 1);
      const int qv = std::clamp(noise_math::round_int(sv), 0, H - 1);
      const std::size_t q = std::size_t(qv) * std::size_t(W) + std::size_t(qu);
      const float zq = frame.depth[q];
      if (!std::isfinite(zq)) {
        sampled_.depth[i] = Frame::kInvalid;
        sampled_.points[i] = sampled_.normals[i] = nan3;
        continue;
      }
      const Eigen::Vector3f& n = frame.normals[q];
      const Eigen::Vector3f ray((su - cx) * inv_fx, (sv - cy) * inv_fy, 1.0f);
      const float denom = n.dot(ray);  // < 0 where the plane faces the jittered ray
      float z = n.dot(frame.points[q]) / denom;
      if (!(denom < -1e-6f) || !(z > 0)) z = zq;  // the plane is edge-on: keep the pixel's depth
      sampled_.depth[i] = z;
      sampled_.points[i] = ray * z;
      sampled_.normals[i] = n;
    }
  });
}

}  // namespace kinsim
