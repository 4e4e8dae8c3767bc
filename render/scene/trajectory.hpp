#pragma once
/// Keyframed rigid motion: linear interpolation of position, slerp of rotation, held constant
/// before the first and after the last keyframe.

#include <vector>

#include <Eigen/Geometry>

namespace kinsim {

struct Keyframe {
  double t = 0.0;  ///< seconds
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

class Trajectory {
 public:
  Trajectory() = default;
  /// A fixed pose.
  explicit Trajectory(const Eigen::Isometry3d& pose);
  /// Keyframes sorted by time (the loader checks they increase strictly).
  explicit Trajectory(std::vector<Keyframe> keys);

  Eigen::Isometry3d at(double t) const;
  /// True when the pose changes anywhere in time.
  bool moves() const;
  const std::vector<Keyframe>& keys() const { return keys_; }

 private:
  std::vector<Keyframe> keys_;
};

}  // namespace kinsim
