#include "render/scene/trajectory.hpp"

#include <algorithm>

namespace kinsim {

namespace {
Eigen::Isometry3d to_pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() = p;
  return pose;
}
}  // namespace

Trajectory::Trajectory(const Eigen::Isometry3d& pose) {
  Keyframe k;
  k.position = pose.translation();
  k.rotation = Eigen::Quaterniond(pose.rotation());
  keys_.push_back(k);
}

Trajectory::Trajectory(std::vector<Keyframe> keys) : keys_(std::move(keys)) {}

Eigen::Isometry3d Trajectory::at(double t) const {
  if (keys_.empty()) return Eigen::Isometry3d::Identity();
  if (t <= keys_.front().t) return to_pose(keys_.front().position, keys_.front().rotation);
  if (t >= keys_.back().t) return to_pose(keys_.back().position, keys_.back().rotation);
  const auto next = std::upper_bound(keys_.begin(), keys_.end(), t,
                                     [](double v, const Keyframe& k) { return v < k.t; });
  const Keyframe& b = *next;
  const Keyframe& a = *(next - 1);
  const double s = (t - a.t) / (b.t - a.t);
  return to_pose(a.position + s * (b.position - a.position), a.rotation.slerp(s, b.rotation));
}

bool Trajectory::moves() const {
  for (std::size_t i = 1; i < keys_.size(); ++i) {
    if ((keys_[i].position - keys_[0].position).norm() > 1e-12 ||
        keys_[i].rotation.angularDistance(keys_[0].rotation) > 1e-12)
      return true;
  }
  return false;
}

}  // namespace kinsim
