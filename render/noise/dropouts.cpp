#include "render/noise/dropouts.hpp"

#include <algorithm>
#include <cmath>

#include "common/parallel.hpp"

namespace kinsim {

namespace {

constexpr double kDeg = M_PI / 180;

/// Whether the hit `p` with inverse depth `inv_p` lies on the tangent plane (n, n_dot_c) of
/// another pixel's hit, to within `tolerance`: fb * |n . (p - c)| / z_p <= jump_px * |n . c|,
/// the disparity difference between p and the plane along p's ray (exact for planes).
inline bool on_plane(const Eigen::Vector3f& n, float n_dot_c, const Eigen::Vector3f& p,
                     float inv_p, float tolerance) {
  return std::abs(n.dot(p) - n_dot_c) * inv_p <= tolerance * std::abs(n_dot_c);
}

}  // namespace

int Dropouts::window_radius(double factor) const {
  return int(std::lround((config_.window_px - 1) / 2.0 / factor));
}

double Dropouts::grazing_probability(double theta) const {
  if (config_.grazing_deg >= 90) return 0.0;
  const double limit = config_.grazing_deg * kDeg, ramp = config_.grazing_ramp_deg * kDeg;
  if (ramp <= 0) return theta >= limit ? 1.0 : 0.0;
  return std::clamp((theta - (limit - ramp)) / (2 * ramp), 0.0, 1.0);
}

void Dropouts::find_rough(const Frame& frame, float tolerance, int radius, int threads) const {
  const int W = frame.width(), H = frame.height();
  const std::size_t n = frame.size();
  inv_depth_.resize(n);
  rough_.resize(n);
  counts_.resize(n);
  const auto& P = frame.points;
  const auto& N = frame.normals;
  parallel_for_chunks(n, threads, 8192, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const float z = P[i].z();
      inv_depth_[i] = std::isfinite(z) && z > 0 ? 1.0f / z : 0.0f;
    }
  });
  // Bit 0: invalid; bit 1: off the surface of the right neighbour; bit 2: of the one below.
  auto jump = [&](std::size_t a, std::size_t c) {
    const bool va = inv_depth_[a] > 0, vc = inv_depth_[c] > 0;
    if (va != vc) return true;
    if (!va) return false;
    return !on_plane(N[a], N[a].dot(P[a]), P[c], inv_depth_[c], tolerance) ||
           !on_plane(N[c], N[c].dot(P[c]), P[a], inv_depth_[a], tolerance);
  };
  parallel_for(std::size_t(H), threads, [&](std::size_t v) {
    for (int u = 0; u < W; ++u) {
      const std::size_t i = v * std::size_t(W) + std::size_t(u);
      std::uint8_t bits = inv_depth_[i] > 0 ? 0 : 1;
      if (u + 1 < W && jump(i, i + 1)) bits |= 2;
      if (int(v) + 1 < H && jump(i, i + std::size_t(W))) bits |= 4;
      rough_[i] = bits;
    }
  });
  // Rough pixels in [u - radius, u + radius] of each row, by a running sum.
  parallel_for(std::size_t(H), threads, [&](std::size_t v) {
    const std::size_t row = v * std::size_t(W);
    auto is_rough = [&](int u) -> int {
      if (u < 0 || u >= W) return 0;
      const std::size_t i = row + std::size_t(u);
      return (rough_[i] & 7) != 0 || (u > 0 && (rough_[i - 1] & 2)) ||
             (v > 0 && (rough_[i - std::size_t(W)] & 4));
    };
    int sum = 0;
    for (int u = -radius; u < radius; ++u) sum += is_rough(u);
    for (int u = 0; u < W; ++u) {
      sum += is_rough(u + radius);
      counts_[row + std::size_t(u)] = std::uint16_t(sum);
      sum -= is_rough(u - radius);
    }
  });
}

bool Dropouts::window_matches(const Frame& frame, int u, int v, float tolerance,
                              int radius) const {
  const int W = frame.width(), H = frame.height();
  const std::size_t c = std::size_t(v) * std::size_t(W) + std::size_t(u);
  const Eigen::Vector3f& n = frame.normals[c];
  const float n_dot_c = n.dot(frame.points[c]);
  int total = 0, consistent = 0;
  for (int y = std::max(0, v - radius); y <= std::min(H - 1, v + radius); ++y) {
    const int x0 = std::max(0, u - radius), x1 = std::min(W - 1, u + radius);
    total += x1 - x0 + 1;
    for (std::size_t j = std::size_t(y) * std::size_t(W) + std::size_t(x0),
                     end = j + std::size_t(x1 - x0) + 1;
         j < end; ++j)
      consistent +=
          inv_depth_[j] > 0 && on_plane(n, n_dot_c, frame.points[j], inv_depth_[j], tolerance);
  }
  return consistent >= config_.min_consistent * total;
}

void Dropouts::apply(Frame& frame, const MatchingScale& matching, const CounterRng& rng,
                     int threads) const {
  if (!config_.enabled) return;
  const int W = frame.width(), H = frame.height();
  const int radius = config_.min_consistent > 0 ? window_radius(matching.factor) : 0;
  const float tolerance = float(config_.jump_px / matching.fb);
  if (radius > 0) find_rough(frame, tolerance, radius, threads);
  const float min_range = float(frame.sensor.min_range), max_range = float(frame.sensor.max_range);
  const bool grazing = config_.grazing_deg < 90;
  const float grazing_from = float(std::cos((config_.grazing_deg - config_.grazing_ramp_deg) * kDeg));
  parallel_for(std::size_t(H), threads, [&](std::size_t v) {
    for (int u = 0; u < W; ++u) {
      const std::size_t i = v * std::size_t(W) + std::size_t(u);
      const float z = frame.depth[i];
      if (!std::isfinite(z)) continue;
      bool lost = config_.range && (z < min_range || z > max_range);
      if (!lost && grazing) {
        const float c = cos_incidence(frame.normals[i], frame.points[i]);
        if (c < grazing_from) {  // inside the ramp: the rare case pays for acos
          const double p = grazing_probability(std::acos(double(c)));
          lost = p >= 1.0 || rng.uniform(i, NoiseStream::kGrazing) < p;
        }
      }
      if (!lost && radius > 0) {
        int rough = 0;
        for (int y = std::max(0, int(v) - radius); y <= std::min(H - 1, int(v) + radius); ++y)
          rough += counts_[std::size_t(y) * std::size_t(W) + std::size_t(u)];
        lost = rough > 0 && !window_matches(frame, u, int(v), tolerance, radius);
      }
      if (lost) frame.depth[i] = Frame::kInvalid;
    }
  });
}

}  // namespace kinsim
