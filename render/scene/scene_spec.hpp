#pragma once
/// A scene as its YAML file describes it, validated, before any mesh is loaded.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/mesh/triangle_mesh.hpp"
#include "render/sensor/noise_config.hpp"
#include "render/scene/trajectory.hpp"
#include "render/sensor/sensor_model.hpp"

namespace kinsim {

/// A scene file that cannot be used. what() is one line: "<file>:<line>: <cause>".
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ShapeSpec {
  enum class Type { kPlane, kBox, kSphere, kCylinder, kCone, kTorus };
  Type type = Type::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  ///< plane: x, y; box: x, y, z
  double radius = 0.0;                             ///< sphere, cylinder, cone
  double height = 0.0;                             ///< cylinder, cone (along local z)
  double major_radius = 0.0, minor_radius = 0.0;   ///< torus
};

const char* shape_type_name(ShapeSpec::Type type);

struct ObjectSpec {
  std::string name;
  std::string class_name;
  std::optional<ShapeSpec> shape;             ///< exactly one of shape and mesh
  std::optional<std::filesystem::path> mesh;  ///< resolved against the scene file's folder
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  std::optional<Rgb8> color;  ///< overrides the mesh's own colours
  /// IR reflectance in [0, 1] for the structured-light sensor; unset: the colour's luma.
  std::optional<double> ir_reflectance;
  Trajectory trajectory;  ///< the pose, keyframed or fixed
  int line = 0;               ///< where the object starts in the file
};

struct CameraSpec {
  /// world_from_optical: x right, y down, z forward.
  Trajectory trajectory;
};

struct SceneSpec {
  std::string file;  ///< as named by the user, for messages; "<default>" for the built-in
  std::filesystem::path base_dir;
  SensorModel sensor = SensorModel::kinect_vga();
  std::uint64_t seed = 0;
  int frames = 1;
  double fps = 30.0;
  NoiseConfig noise;
  CameraSpec camera;
  std::vector<ObjectSpec> objects;

  double frame_time(int index) const { return index / fps; }
};

/// Parses and validates a scene; unknown keys, wrong types and bad values are errors.
SceneSpec load_scene(const std::filesystem::path& file);
/// The same from text; `display_name` names it in messages, `base_dir` resolves mesh paths.
SceneSpec parse_scene(const std::string& yaml, const std::string& display_name,
                      const std::filesystem::path& base_dir);

/// World frame (z up) to optical frame rotation for a camera at `position` looking at
/// `look_at` with `up`; throws std::invalid_argument when they are degenerate.
Eigen::Isometry3d look_at_pose(const Eigen::Vector3d& position, const Eigen::Vector3d& look_at,
                               const Eigen::Vector3d& up);

}  // namespace kinsim
