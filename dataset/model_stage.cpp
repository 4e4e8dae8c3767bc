#include "dataset/model_stage.hpp"

#include <cmath>

#include "render/mesh/primitives.hpp"

namespace kinsim {

namespace {
constexpr double kFloorSize = 12.0;  ///< m: past the sensor's 4.5 m range from any view
const Rgb8 kFloorColor{150, 140, 125};
const Rgb8 kWallColor{225, 220, 205};
constexpr double kWallThickness = 0.1;  ///< m

/// Four walls on the square of the room's half-extent around `centre`, as one object.
WorldObject walls(const RoomSpec& room, const Eigen::Vector3d& centre) {
  Model m;
  m.source = "walls";
  const double e = room.half_extent, t = kWallThickness, h = room.wall_height;
  for (int side = 0; side < 4; ++side) {
    const bool along_x = side < 2;
    const double sign = side % 2 ? -1.0 : 1.0;
    ModelPart part;
    part.mesh = primitives::box(along_x ? Eigen::Vector3d(2 * e + 2 * t, t, h)
                                        : Eigen::Vector3d(t, 2 * e + 2 * t, h));
    const Eigen::Vector3f offset =
        (along_x ? Eigen::Vector3d(centre.x(), centre.y() + sign * (e + t / 2), h / 2)
                 : Eigen::Vector3d(centre.x() + sign * (e + t / 2), centre.y(), h / 2))
            .cast<float>();
    for (Eigen::Vector3f& v : part.mesh.vertices) v += offset;
    m.parts.push_back(std::move(part));
  }
  WorldObject w;
  w.name = "walls";
  w.class_name = "walls";
  w.model = std::make_shared<const Model>(std::move(m));
  w.color = kWallColor;
  w.trajectory = Trajectory(Eigen::Isometry3d::Identity());
  return w;
}
}  // namespace

ModelStage::ModelStage(const DatasetInstance& instance, bool floor)
    : ModelStage(instance, floor, nullptr, ViewSpec{}, 0) {}

ModelStage::ModelStage(const DatasetInstance& instance, bool floor, const RoomSpec* room,
                       const ViewSpec& views, std::uint64_t spec_seed)
    : instance_(instance.instance_id - 1) {
  WorldObject object;
  object.name = instance.key;
  object.class_name = instance.class_name;
  object.model = instance_model(instance);
  object.scale = instance.scale;
  object.trajectory = Trajectory(Eigen::Isometry3d::Identity());
  const std::vector<Eigen::Affine3d> placed = object.part_transforms(0.0);
  for (std::size_t p = 0; p < placed.size(); ++p)
    for (const Eigen::Vector3f& v : object.model->parts[p].mesh.vertices)
      bounds_.extend(placed[p] * v.cast<double>());
  std::vector<WorldObject> objects{std::move(object)};
  if (floor) {
    WorldObject f;
    f.name = "floor";
    f.class_name = "floor";
    ModelPart part;
    part.mesh = primitives::plane(kFloorSize, kFloorSize);
    Model m;
    m.source = "floor";
    m.parts.push_back(std::move(part));
    f.model = std::make_shared<const Model>(std::move(m));
    f.color = kFloorColor;
    f.trajectory = Trajectory(Eigen::Isometry3d::Identity());
    objects.push_back(std::move(f));
  }
  if (room) {
    alone_world_ = World::assemble(objects, Trajectory(Eigen::Isometry3d::Identity()));
    alone_caster_ =
        std::make_unique<Caster>(alone_world_, CastOptions{1, CastStrategy::kInstanced});
    alone_caster_->update(0.0);
    walls_label_ = static_cast<std::uint16_t>(objects.size() + 1);
    objects.push_back(walls(*room, bounds_.center()));
    furniture_ = place_room_furniture(*room, views, spec_seed, instance, bounds_);
    for (std::size_t k = 0; k < furniture_.size(); ++k) {
      WorldObject o;
      o.name = furniture_[k].key;
      o.class_name = furniture_[k].class_name;
      o.model = furniture_[k].model;
      o.trajectory = Trajectory(furniture_[k].pose);
      objects.push_back(std::move(o));
    }
  }
  world_ = World::assemble(std::move(objects), Trajectory(Eigen::Isometry3d::Identity()));
  caster_ = std::make_unique<Caster>(world_, CastOptions{1, CastStrategy::kInstanced});
  caster_->update(0.0);
}

Eigen::Isometry3d ModelStage::camera(double azimuth_deg, double distance, double height) const {
  const double a = azimuth_deg * M_PI / 180.0;
  const Eigen::Vector3d target = bounds_.center();
  const Eigen::Vector3d position(target.x() + distance * std::cos(a),
                                 target.y() + distance * std::sin(a), height);
  return look_at_pose(position, target, Eigen::Vector3d::UnitZ());
}

void ModelStage::render(const SensorModel& sensor, const Eigen::Isometry3d& world_from_camera,
                        const NoiseModel* noise, std::uint64_t seed, Frame& frame) const {
  caster_->cast(sensor, world_from_camera, frame);
  frame.index = 0;
  frame.time = 0.0;
  if (noise && noise->config().enabled()) noise->apply(frame, *caster_, seed);
  frame.objects.clear();
  for (const WorldObject& o : world_.objects())
    frame.objects.push_back({o.name, o.instance_id, o.pose_at(0.0), false});
}

void ModelStage::render_unoccluded(const SensorModel& sensor,
                                   const Eigen::Isometry3d& world_from_camera, Frame& frame) const {
  (alone_caster_ ? *alone_caster_ : *caster_).cast(sensor, world_from_camera, frame);
}

}  // namespace kinsim
