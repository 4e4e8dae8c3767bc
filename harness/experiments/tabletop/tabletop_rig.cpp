#include "harness/experiments/tabletop/tabletop_rig.hpp"

#include <cmath>

#include "common/numbers.hpp"
#include "procedural/household_objects.hpp"
#include "render/mesh/primitives.hpp"
#include "render/scene/scene_spec.hpp"

namespace kinsim::harness {

namespace {

constexpr double kTableTop = 0.74;  ///< m, height of the table's top surface
const Eigen::Vector3d kTableCentre(1.0, 0.0, kTableTop);

std::shared_ptr<const Model> mesh_model(TriangleMesh mesh, const std::string& source) {
  auto m = std::make_shared<Model>();
  ModelPart part;
  part.mesh = std::move(mesh);
  m->parts.push_back(std::move(part));
  m->source = source;
  return m;
}

WorldObject object(const std::string& name, const std::string& cls,
                   std::shared_ptr<const Model> model, const Eigen::Isometry3d& pose,
                   const Rgb8& color) {
  WorldObject o;
  o.name = name;
  o.class_name = cls;
  o.model = std::move(model);
  o.color = color;
  o.trajectory = Trajectory(pose);
  return o;
}

NoiseConfig kinect_noise() {
  return *NoiseConfig::preset("kinect");
}

Eigen::Isometry3d camera_around(const Eigen::Vector3d& centre, double azimuth, double elevation,
                                double distance) {
  const Eigen::Vector3d eye =
      centre + distance * Eigen::Vector3d(-std::cos(elevation) * std::cos(azimuth),
                                          -std::cos(elevation) * std::sin(azimuth),
                                          std::sin(elevation));
  return look_at_pose(eye, centre, Eigen::Vector3d::UnitZ());
}

}  // namespace

TableRig::TableRig(const std::vector<TableItem>& items, int threads, const SensorModel& sensor)
    : noise_(kinect_noise()), sensor_(sensor) {
  std::vector<WorldObject> objects;
  objects.push_back(object("floor", "floor", mesh_model(primitives::plane(8, 8), "floor"),
                           Eigen::Isometry3d::Identity(), {140, 130, 120}));
  Eigen::Isometry3d wall = Eigen::Isometry3d::Identity();
  wall.translate(Eigen::Vector3d(2.6, 0, 1.5));
  wall.rotate(Eigen::AngleAxisd(-0.5 * kPi, Eigen::Vector3d::UnitY()));
  objects.push_back(
      object("wall", "wall", mesh_model(primitives::plane(3, 8), "wall"), wall, {220, 220, 210}));
  Eigen::Isometry3d top = Eigen::Isometry3d::Identity();
  top.translate(kTableCentre - Eigen::Vector3d(0, 0, 0.02));
  objects.push_back(object("table_top", "table",
                           mesh_model(primitives::box({0.8, 1.2, 0.04}), "table top"), top,
                           {160, 110, 70}));
  for (const double x : {-0.35, 0.35})
    for (const double y : {-0.55, 0.55}) {
      Eigen::Isometry3d leg = Eigen::Isometry3d::Identity();
      leg.translate(kTableCentre + Eigen::Vector3d(x, y, -0.37 - 0.04));
      objects.push_back(object("leg", "table", mesh_model(primitives::cylinder(0.025, 0.7), "leg"),
                               leg, {90, 60, 40}));
    }
  first_item_id_ = std::uint16_t(objects.size() + 1);
  for (const TableItem& item : items) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(kTableCentre + Eigen::Vector3d(item.position.x(), item.position.y(), 0));
    pose.rotate(Eigen::AngleAxisd(item.yaw, Eigen::Vector3d::UnitZ()));
    item_poses_.push_back(pose);
    auto model = std::make_shared<Model>(procedural::build_household_object(item.name, item.seed));
    WorldObject o = object(item.name, item.name, model, pose, {200, 200, 200});
    o.color.reset();  // the generator's own colour
    objects.push_back(std::move(o));
  }
  world_ = World::assemble(std::move(objects), Trajectory(Eigen::Isometry3d::Identity()));
  caster_ = std::make_unique<Caster>(world_, CastOptions{threads, CastStrategy::kInstanced});
  caster_->update(0.0);
}

const Frame& TableRig::render(int index, double azimuth, std::uint64_t seed) {
  // A robot's head at the table: 0.95 m from its centre, 0.6 m above its top.
  return render(index, azimuth, std::atan2(0.6, 0.95), std::hypot(0.95, 0.6), seed);
}

const Frame& TableRig::render(int index, double azimuth, double elevation, double distance,
                              std::uint64_t seed) {
  const Eigen::Isometry3d pose = camera_around(kTableCentre, azimuth, elevation, distance);
  caster_->cast(sensor_, pose, frame_);
  frame_.world_from_camera = pose;
  frame_.index = index;
  noise_.apply(frame_, *caster_, seed);
  return frame_;
}

}  // namespace kinsim::harness
