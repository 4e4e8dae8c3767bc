#include "render/sequence/sequence_renderer.hpp"

#include <algorithm>

#include "common/parallel.hpp"

namespace kinsim {

namespace {
bool same_transform(const Eigen::Affine3d& a, const Eigen::Affine3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() < 1e-12;
}
}  // namespace

SequenceRenderer::SequenceRenderer(SceneSpec spec, RenderOptions options)
    : spec_(std::move(spec)), options_(options), noise_(spec_.noise) {
  world_ = World::build(spec_, &warnings_);
  caster_ = std::make_unique<Caster>(world_, CastOptions{options_.threads, options_.strategy});
}

SequenceRenderer::~SequenceRenderer() = default;

std::vector<std::uint8_t> SequenceRenderer::moved_objects(int index) const {
  std::vector<std::uint8_t> moved(world_.objects().size(), 0);
  if (index == 0) return moved;
  const double t0 = spec_.frame_time(index - 1), t1 = spec_.frame_time(index);
  for (std::size_t o = 0; o < moved.size(); ++o) {
    const WorldObject& obj = world_.objects()[o];
    if (!obj.moves()) continue;
    const auto a = obj.part_transforms(t0), b = obj.part_transforms(t1);
    for (std::size_t p = 0; p < a.size(); ++p) moved[o] |= !same_transform(a[p], b[p]);
  }
  return moved;
}

const std::vector<std::uint16_t>& SequenceRenderer::instance_ids_of(int index) {
  if (cached_index_ != index) {
    const double t = spec_.frame_time(index);
    Frame f;
    caster_->update(t);
    caster_->cast(spec_.sensor, world_.camera_at(t), f);
    cached_ids_ = std::move(f.instance_id);
    cached_index_ = index;
  }
  return cached_ids_;
}

Frame SequenceRenderer::render(int index) {
  Frame frame;
  render(index, frame);
  return frame;
}

void SequenceRenderer::render(int index, Frame& frame) {
  const std::vector<std::uint8_t> moved = moved_objects(index);
  const bool any_moved = std::find(moved.begin(), moved.end(), 1) != moved.end();
  // The motion mask needs where moved objects were one frame earlier.
  if (any_moved) instance_ids_of(index - 1);

  const double t = spec_.frame_time(index);
  caster_->update(t);
  // The cast fills the motion flags from this frame's and the previous frame's instance ids;
  // this frame's ids are then kept for the next call.
  const MotionReference reference{cached_ids_.data(), moved.data()};
  caster_->cast(spec_.sensor, world_.camera_at(t), frame, nullptr,
                any_moved ? &reference : nullptr);
  cached_ids_.assign(frame.instance_id.begin(), frame.instance_id.end());
  cached_index_ = index;
  frame.index = index;
  frame.time = t;
  if (spec_.noise.enabled()) noise_.apply(frame, *caster_, spec_.seed);
  for (std::size_t o = 0; o < world_.objects().size(); ++o) {
    const WorldObject& obj = world_.objects()[o];
    frame.objects.push_back({obj.name, obj.instance_id, obj.pose_at(t), moved[o] != 0});
  }
}

}  // namespace kinsim
