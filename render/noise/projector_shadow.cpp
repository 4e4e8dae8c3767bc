#include "render/noise/projector_shadow.hpp"

#include <cmath>

#include "common/parallel.hpp"

namespace kinsim {

void ProjectorShadow::apply(Frame& frame, const Caster& caster) const {
  if (!config_.enabled) return;
  const std::size_t n = frame.size();
  const int threads = caster.threads();
  const Eigen::Vector3f projector(float(frame.sensor.baseline), 0.f, 0.f);  // optical frame
  const Eigen::Affine3f world_from_camera(frame.world_from_camera.matrix().cast<float>());
  const Eigen::Vector3f projector_world = world_from_camera * projector;
  from_.resize(n);
  to_.resize(n);
  trace_.resize(n);
  const std::size_t W = std::size_t(frame.width());
  parallel_for(std::size_t(frame.height()), threads, [&](std::size_t v) {
    for (std::size_t i = v * W; i < (v + 1) * W; ++i) {
      to_[i] = projector_world;
      trace_[i] = 0;
      if (!std::isfinite(frame.depth[i])) continue;
      const Eigen::Vector3f& p = frame.points[i];
      // Normals face the camera; a surface facing away from the projector is in its own shadow.
      if (frame.normals[i].dot(projector - p) <= 0.f) {
        frame.depth[i] = Frame::kInvalid;
        frame.points[i] = Eigen::Vector3f::Constant(Frame::kInvalid);
        continue;
      }
      from_[i] = world_from_camera * p;
      trace_[i] = 1;
    }
  });
  caster.occluded(from_, to_, trace_, blocked_);
  parallel_for_chunks(n, threads, 4096, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      if (!blocked_[i]) continue;
      frame.depth[i] = Frame::kInvalid;
      frame.points[i] = Eigen::Vector3f::Constant(Frame::kInvalid);
    }
  });
}

}  // namespace kinsim
