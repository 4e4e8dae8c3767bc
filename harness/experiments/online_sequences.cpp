#include "harness/experiments/online_sequences.hpp"

#include <Eigen/Geometry>

#include "common/numbers.hpp"

namespace kinsim::harness {

namespace {

/// A rotation given as roll, pitch, yaw in degrees (about fixed x, then y, then z), as a scene
/// file's rotation_deg is read.
Eigen::Quaterniond rotation_deg(double roll, double pitch, double yaw) {
  constexpr double kDeg = kPi / 180.0;
  return Eigen::AngleAxisd(yaw * kDeg, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch * kDeg, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll * kDeg, Eigen::Vector3d::UnitX());
}

Keyframe key(double t, const Eigen::Vector3d& position,
             const Eigen::Quaterniond& rotation = Eigen::Quaterniond::Identity()) {
  Keyframe k;
  k.t = t;
  k.position = position;
  k.rotation = rotation;
  return k;
}

/// A static object; `line` is where the scene file this replaces had it.
ObjectSpec object(const std::string& name, const ShapeSpec& shape, const Rgb8& color,
                  const Keyframe& pose, int line) {
  ObjectSpec o;
  o.name = name;
  o.class_name = name;
  o.shape = shape;
  o.color = color;
  o.trajectory = Trajectory(std::vector<Keyframe>{pose});
  o.line = line;
  return o;
}

ShapeSpec plane(double x, double y) {
  ShapeSpec s;
  s.type = ShapeSpec::Type::kPlane;
  s.size = {x, y, 0.0};
  return s;
}

ShapeSpec box(double x, double y, double z) {
  ShapeSpec s;
  s.type = ShapeSpec::Type::kBox;
  s.size = {x, y, z};
  return s;
}

ShapeSpec round(ShapeSpec::Type type, double radius, double height) {
  ShapeSpec s;
  s.type = type;
  s.radius = radius;
  s.height = height;
  return s;
}

ShapeSpec torus(double major_radius, double minor_radius) {
  ShapeSpec s;
  s.type = ShapeSpec::Type::kTorus;
  s.major_radius = major_radius;
  s.minor_radius = minor_radius;
  return s;
}

/// The default scene's room without its ball: floor, wall, a box and a cylinder.
std::vector<ObjectSpec> room_objects() {
  return {
      object("floor", plane(8, 8), {150, 140, 120}, Keyframe{}, 10),
      object("wall", plane(3, 6), {210, 210, 200}, key(0, {3, 0, 1.5}, rotation_deg(0, 90, 0)), 14),
      object("box", box(0.4, 0.4, 0.4), {60, 120, 200},
             key(0, {2.2, 0.6, 0.2}, rotation_deg(0, 0, 30)), 19),
      object("static-cylinder", round(ShapeSpec::Type::kCylinder, 0.15, 0.6), {90, 170, 80},
             key(0, {2.0, -0.7, 0.3}), 24)};
}

/// The moving shape: from y = -0.5 to 0.5 m in front of the wall over the first second.
ObjectSpec moving_object(const OnlineSequence& s) {
  ObjectSpec o = object(s.name, s.shape, {220, 60, 50}, Keyframe{}, 29);
  o.class_name = s.shape_class;
  const Eigen::Quaterniond turn =
      s.upright ? rotation_deg(0, 90, 0) : Eigen::Quaterniond::Identity();
  o.trajectory = Trajectory({key(0.0, {1.6, -0.5, s.z}, turn), key(1.0, {1.6, 0.5, s.z}, turn)});
  return o;
}

/// The sensor 1 m above the floor, looking at the wall.
Trajectory camera() {
  const Eigen::Vector3d position(0, 0, 1.0);
  const Eigen::Isometry3d look = look_at_pose(position, {3, 0, 0.5}, {0, 0, 1});
  return Trajectory(std::vector<Keyframe>{key(0, position, Eigen::Quaterniond(look.rotation()))});
}

}  // namespace

std::vector<OnlineSequence> online_sequences(int frames) {
  using Type = ShapeSpec::Type;
  return {{"ball", "sphere", round(Type::kSphere, 0.15, 0.0), 0.15, false, frames},
          {"cylinder", "cylinder", round(Type::kCylinder, 0.1, 0.45), 0.225, false, frames},
          {"cone", "cone", round(Type::kCone, 0.15, 0.4), 0.2, false, frames},
          {"torus", "torus", torus(0.16, 0.06), 0.22, true, frames}};
}

SceneSpec online_scene(const OnlineSequence& sequence, const std::string& sensor) {
  SceneSpec spec;
  spec.file = "<online " + sequence.name + ">";
  spec.base_dir = ".";
  spec.sensor = *SensorModel::preset("kinect-qvga");
  if (const auto s = SensorModel::preset(sensor)) spec.sensor = *s;
  spec.seed = 11;
  spec.frames = sequence.frames;
  spec.fps = 30;
  spec.noise = *NoiseConfig::preset("kinect");
  spec.camera.trajectory = camera();
  spec.objects = room_objects();
  spec.objects.push_back(moving_object(sequence));
  return spec;
}

}  // namespace kinsim::harness
