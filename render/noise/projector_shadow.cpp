#include "render/noise/projector_shadow.hpp"

#include <cmath>

#include "common/parallel.hpp"

namespace kinsim {

/// A pixel is lit when it has a return and its surface faces the projector; the caster then
/// traces one occlusion ray per lit pixel, from its hit to the projector, and what is blocked
/// loses its depth too.
void ProjectorShadow::apply(Frame& frame, const Caster& caster) const {
  if (!config_.enabled) return;
  const int W = frame.width(), H = frame.height();
  const Eigen::Vector3f projector(float(frame.sensor.baseline), 0.f, 0.f);  // optical frame
  const Eigen::Vector3f nan3 = Eigen::Vector3f::Constant(Frame::kInvalid);
  lit_.resize(frame.size());
  // Normals face the camera; a surface facing away from the projector is in its own shadow.
  parallel_for(std::size_t(H), caster.threads(), [&](std::size_t v) {
    for (std::size_t i = v * std::size_t(W), end = i + std::size_t(W); i < end; ++i) {
      lit_[i] = 0;
      if (!std::isfinite(frame.depth[i])) continue;
      if (frame.normals[i].dot(projector - frame.points[i]) <= 0.f) {
        frame.depth[i] = Frame::kInvalid;
        frame.points[i] = nan3;
        continue;
      }
      lit_[i] = 1;
    }
  });
  caster.occluded_towards(frame.world_from_camera, projector, W, H, frame.points, lit_);
  // What still has depth but is no longer lit is blocked on its way to the projector.
  parallel_for(std::size_t(H), caster.threads(), [&](std::size_t v) {
    for (std::size_t i = v * std::size_t(W), end = i + std::size_t(W); i < end; ++i) {
      if (lit_[i] || !std::isfinite(frame.depth[i])) continue;
      frame.depth[i] = Frame::kInvalid;
      frame.points[i] = nan3;
    }
  });
}

}  // namespace kinsim
