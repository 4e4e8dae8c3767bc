#include "render/dataset/model_stage.hpp"

#include <cmath>

#include "meshes/procedural/primitives.hpp"

namespace kinsim {

namespace {
constexpr double kFloorSize = 12.0;  ///< m: past the sensor's 4.5 m range from any view
const Rgb8 kFloorColor{150, 140, 125};
}  // namespace

ModelStage::ModelStage(const DatasetInstance& instance, bool floor)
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

}  // namespace kinsim
