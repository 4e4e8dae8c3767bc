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
  // Shadows are tested on the jittered hit: the pattern the camera sees at a pixel is the one
  // the projector put on the point that pixel samples.
  lateral_.apply(frame, caster, rng);
  shadow_.apply(frame, caster);
  axial_.apply(frame, rng, threads);
  quantizer_.apply(frame, matching.fb, threads);
  dropouts_.apply(frame, matching, rng, threads);
  finish(frame, threads);
}

void NoiseModel::finish(Frame& frame, int threads) const {
  rays_.build(frame.sensor);
  const std::size_t W = std::size_t(frame.width());
  const Eigen::Vector3f nan3 = Eigen::Vector3f::Constant(Frame::kInvalid);
  parallel_for(std::size_t(frame.height()), threads, [&](std::size_t v) {
    for (std::size_t u = 0; u < W; ++u) {
      const std::size_t i = v * W + u;
      const float z = frame.depth[i];
      if (std::isfinite(z)) {
        frame.points[i] = Eigen::Vector3f(rays_.x[u], rays_.y[v], 1.0f) * z;
      } else {
        frame.points[i] = frame.normals[i] = nan3;
      }
    }
  });
}

}  // namespace kinsim
