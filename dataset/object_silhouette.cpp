#include "dataset/object_silhouette.hpp"

#include <algorithm>

namespace kinsim::bop {

namespace {

constexpr std::uint16_t kObject = 1;

void object_pixels(const Frame& frame, std::vector<std::uint8_t>& mask) {
  mask.resize(frame.size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = frame.instance_id[i] == kObject;
}

bool touches_border(const std::vector<std::uint8_t>& mask, int width, int height) {
  for (int u = 0; u < width; ++u)
    if (mask[static_cast<std::size_t>(u)] ||
        mask[static_cast<std::size_t>((height - 1) * width + u)])
      return true;
  for (int v = 0; v < height; ++v)
    if (mask[static_cast<std::size_t>(v * width)] ||
        mask[static_cast<std::size_t>(v * width + width - 1)])
      return true;
  return false;
}

/// The sensor with its image grown by its own size on every side, the same rays for the
/// pixels the two share.
SensorModel canvas_around(const SensorModel& sensor) {
  SensorModel s = sensor;
  s.width = 3 * sensor.width;
  s.height = 3 * sensor.height;
  s.cx = sensor.cx + sensor.width;
  s.cy = sensor.cy + sensor.height;
  return s;
}

}  // namespace

PixelBox mask_box(const std::vector<std::uint8_t>& mask, int width, int height, int x0, int y0) {
  int x_min = width, y_min = height, x_max = -1, y_max = -1;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      if (!mask[static_cast<std::size_t>(v * width + u)]) continue;
      x_min = std::min(x_min, u);
      x_max = std::max(x_max, u);
      y_min = std::min(y_min, v);
      y_max = std::max(y_max, v);
    }
  if (x_max < 0) return {};
  return {x_min - x0, y_min - y0, x_max - x_min + 1, y_max - y_min + 1};
}

ObjectSilhouette::ObjectSilhouette(const WorldObject& object) {
  world_ = World::assemble({object}, Trajectory(Eigen::Isometry3d::Identity()));
  caster_ = std::make_unique<Caster>(world_, CastOptions{1, CastStrategy::kInstanced});
  caster_->update(0.0);
}

void ObjectSilhouette::render(const SensorModel& sensor, const Eigen::Isometry3d& world_from_camera,
                              Silhouette& out) {
  caster_->cast(sensor, world_from_camera, frame_);
  object_pixels(frame_, out.mask);
  out.box = mask_box(out.mask, sensor.width, sensor.height);
  out.pixels = static_cast<std::size_t>(std::count(out.mask.begin(), out.mask.end(), 1));
  if (out.box.empty() || !touches_border(out.mask, sensor.width, sensor.height)) return;
  const SensorModel canvas = canvas_around(sensor);
  caster_->cast(canvas, world_from_camera, frame_);
  object_pixels(frame_, whole_);
  out.box = mask_box(whole_, canvas.width, canvas.height, sensor.width, sensor.height);
  out.pixels = static_cast<std::size_t>(std::count(whole_.begin(), whole_.end(), 1));
}

}  // namespace kinsim::bop
