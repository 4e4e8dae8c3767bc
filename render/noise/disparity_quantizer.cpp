#include "render/noise/disparity_quantizer.hpp"

#include <cmath>

#include "common/parallel.hpp"

namespace kinsim {

float DisparityQuantizer::quantize(float z, double fb) const {
  const double steps = config_.steps_per_px;
  const double level = std::round(steps * fb / double(z));  // disparity in 1/steps px
  if (!(level > 0)) return Frame::kInvalid;
  double q = fb * steps / level;
  if (config_.depth_unit > 0) q = std::round(q / config_.depth_unit) * config_.depth_unit;
  return float(q);
}

void DisparityQuantizer::apply(Frame& frame, double fb, int threads) const {
  if (!config_.enabled) return;
  parallel_for_chunks(frame.size(), threads, 8192, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i)
      if (std::isfinite(frame.depth[i])) frame.depth[i] = quantize(frame.depth[i], fb);
  });
}

}  // namespace kinsim
