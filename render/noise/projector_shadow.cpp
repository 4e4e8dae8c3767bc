#include "render/noise/projector_shadow.hpp"

#include <embree3/rtcore.h>

#include <cmath>

#include "common/parallel.hpp"

namespace kinsim {

namespace {
constexpr int kTile = 4;  // 4x4 pixels, one 16-ray packet
}  // namespace

/// One occlusion ray per lit pixel, from its hit to the projector, in 16-ray packets over 4x4
/// tiles as coherent as the camera's own. Caster::occluded traces such packets too, but flags
/// them RTC_INTERSECT_CONTEXT_FLAG_COHERENT — which these rays, sharing no origin, are not —
/// and Embree 3.13's AVX-512 coherent packet path has been seen to spin forever on them.
/// Flagged incoherent, the same packets are as fast and always return.
void ProjectorShadow::apply(Frame& frame, const Caster& caster) const {
  if (!config_.enabled) return;
  const int W = frame.width(), H = frame.height();
  const Eigen::Vector3f projector(float(frame.sensor.baseline), 0.f, 0.f);  // optical frame
  const Eigen::Affine3f world_from_camera(frame.world_from_camera.matrix().cast<float>());
  const Eigen::Vector3f projector_world = world_from_camera * projector;
  const RTCScene scene = static_cast<RTCScene>(caster.embree_scene());
  const Eigen::Vector3f nan3 = Eigen::Vector3f::Constant(Frame::kInvalid);
  auto lose = [&](std::size_t i) {
    frame.depth[i] = Frame::kInvalid;
    frame.points[i] = nan3;
  };
  const int tiles_x = (W + kTile - 1) / kTile, strips = (H + kTile - 1) / kTile;
  parallel_for(std::size_t(strips), caster.threads(), [&](std::size_t strip) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    alignas(64) RTCRay16 r;
    alignas(64) int valid[16];
    std::size_t pixel[16];
    for (int tx = 0; tx < tiles_x; ++tx) {
      int active = 0;
      for (int k = 0; k < 16; ++k) {
        const int u = tx * kTile + (k & 3), v = int(strip) * kTile + (k >> 2);
        valid[k] = 0;
        // Inactive lanes still hold finite data that can hit nothing (mask 0).
        r.org_x[k] = r.org_y[k] = r.org_z[k] = 0.f;
        r.dir_x[k] = 1.f, r.dir_y[k] = r.dir_z[k] = 0.f;
        r.tnear[k] = 0.f, r.tfar[k] = 0.f, r.time[k] = 0.f;
        r.mask[k] = 0u, r.id[k] = unsigned(k), r.flags[k] = 0;
        if (u >= W || v >= H) continue;
        const std::size_t i = std::size_t(v) * std::size_t(W) + std::size_t(u);
        if (!std::isfinite(frame.depth[i])) continue;
        const Eigen::Vector3f& p = frame.points[i];
        // Normals face the camera; a surface facing away from the projector is in its own
        // shadow.
        if (frame.normals[i].dot(projector - p) <= 0.f) {
          lose(i);
          continue;
        }
        const Eigen::Vector3f o = world_from_camera * p, d = projector_world - o;
        r.org_x[k] = o.x(), r.org_y[k] = o.y(), r.org_z[k] = o.z();
        r.dir_x[k] = d.x(), r.dir_y[k] = d.y(), r.dir_z[k] = d.z();
        r.tnear[k] = 1e-4f;  // leave the surface the segment starts on
        r.tfar[k] = 1.0f;    // end at the projector
        r.mask[k] = 0xFFFFFFFFu;
        valid[k] = -1;
        pixel[k] = i;
        ++active;
      }
      if (active == 0) continue;
      rtcOccluded16(valid, scene, &context, &r);
      for (int k = 0; k < 16; ++k)
        if (valid[k] && r.tfar[k] < 0) lose(pixel[k]);  // Embree sets tfar = -inf on a hit
    }
  });
}

}  // namespace kinsim
