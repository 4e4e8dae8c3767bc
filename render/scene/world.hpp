#pragma once
/// A scene made concrete: meshes loaded and shared, class and instance ids assigned, and the
/// pose of every object and of the camera available at any time.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "render/mesh/model.hpp"
#include "render/scene/scene_spec.hpp"

namespace kinsim {

struct WorldObject {
  std::string name;
  std::string class_name;
  std::uint16_t class_id = 0;     ///< 1-based index into World::classes
  std::uint16_t instance_id = 0;  ///< 1-based index into World::objects
  std::shared_ptr<const Model> model;
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  std::optional<Rgb8> color;
  std::optional<double> ir_reflectance;  ///< unset: the surface colour's luma
  Trajectory trajectory;

  Eigen::Isometry3d pose_at(double t) const { return trajectory.at(t); }
  /// World transform of each model part at time t (pose, then scale, then the model's own).
  std::vector<Eigen::Affine3d> part_transforms(double t) const;
  /// True when the object or one of its parts moves at some time.
  bool moves() const { return trajectory.moves() || model->animated(); }
};

class World {
 public:
  /// Loads the scene's meshes (each file once) and tessellates its primitives. Throws
  /// SceneError "<scene>:<line>: <mesh error>" when a mesh cannot be used; warnings (dropped
  /// triangles) are appended to `warnings`.
  static World build(const SceneSpec& spec, std::vector<std::string>* warnings = nullptr);
  /// A world of objects whose models are already made (generated ones, a dataset's rig).
  /// Ids are assigned as build() assigns them: classes by first appearance, instances by order.
  static World assemble(std::vector<WorldObject> objects, Trajectory camera);

  const std::vector<WorldObject>& objects() const { return objects_; }
  const std::vector<std::string>& classes() const { return classes_; }
  /// Optical frame of the camera in the world at time t.
  Eigen::Isometry3d camera_at(double t) const { return camera_.at(t); }
  const Trajectory& camera_trajectory() const { return camera_; }

 private:
  std::vector<WorldObject> objects_;
  std::vector<std::string> classes_;
  Trajectory camera_;
};

/// The model a primitive shape stands for (a sphere is exact for the caster).
Model primitive_model(const ShapeSpec& shape);

}  // namespace kinsim
