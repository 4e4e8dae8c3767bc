#pragma once
/// One rendered frame: the contract between the renderer, the writers and the core.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "render/mesh/triangle_mesh.hpp"
#include "render/sensor/sensor_model.hpp"

namespace kinsim {

/// Pose of a scene object in the world at the frame's time.
struct ObjectPose {
  std::string name;
  std::uint16_t instance_id = 0;
  Eigen::Isometry3d world_from_object = Eigen::Isometry3d::Identity();
  bool moved = false;  ///< pose differs from the previous frame's
};

/// A plain struct of per-pixel arrays, row-major, index = v * width + u. Invalid pixels (no
/// return) hold NaN in depth, points and normals and 0 in class/instance ids.
struct Frame {
  int index = 0;
  double time = 0.0;  ///< seconds, index / fps
  SensorModel sensor;
  /// Pose of the optical frame (x right, y down, z forward) in the world (z up).
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();

  std::vector<float> depth;                ///< m along the optical axis, as the sensor reports it
  std::vector<float> gt_depth;             ///< m, noise-free ray-cast depth
  std::vector<Eigen::Vector3f> points;     ///< optical frame, consistent with depth
  std::vector<Eigen::Vector3f> normals;    ///< geometric normal, optical frame, facing the camera
  std::vector<std::uint16_t> class_id;     ///< 0 = no hit, else index+1 into the class table
  std::vector<std::uint16_t> instance_id;  ///< 0 = no hit, else object index+1
  std::vector<Rgb8> rgb;
  /// Ground-truth motion, bit flags: kMovedHere where the surface hit now moved since the
  /// previous frame, kMovedAway where a surface that moved was hit in the previous frame. A
  /// pixel is in the motion mask when either is set.
  std::vector<std::uint8_t> motion;
  std::vector<ObjectPose> objects;

  int width() const { return sensor.width; }
  int height() const { return sensor.height; }
  std::size_t size() const { return depth.size(); }

  /// Sizes every array for the sensor and marks every pixel invalid.
  void reset(const SensorModel& s);
  /// Sizes every array for the sensor, keeping storage (and stale values) when the size is
  /// unchanged: for producers that overwrite every pixel, like the caster.
  void resize(const SensorModel& s);

  static constexpr float kInvalid = std::numeric_limits<float>::quiet_NaN();
  static constexpr std::uint8_t kMovedHere = 1;
  static constexpr std::uint8_t kMovedAway = 2;
};

}  // namespace kinsim
