#pragma once
/// The tabletop experiment's renders (KTH §5.2): a furnished table with household objects on
/// it, seen by a Kinect with its noise, from a view sphere around the table's centre (training
/// views of one object) or from a robot's head circling it slowly (testing).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/cloud/organized_cloud.hpp"
#include "harness/frame_cloud.hpp"
#include "render/cast/caster.hpp"
#include "render/frame/frame.hpp"
#include "render/noise/noise_model.hpp"
#include "render/scene/world.hpp"

namespace kinsim::harness {

/// An object on the table: generator name (procedural/ household objects), seed, and
/// where it stands in the table's frame (x away from the camera's start, y left, on the top).
struct TableItem {
  std::string name;
  std::uint64_t seed = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double yaw = 0;  ///< rad about the vertical
};

/// A table (top 1.2 x 0.8 m at 0.74 m) with a floor and a wall behind it, the items on it, seen
/// from `radius` m away at `height` m, the camera circling the table at azimuth(i) looking at
/// its centre.
class TableRig {
 public:
  TableRig(const std::vector<TableItem>& items, int threads,
           const SensorModel& sensor = SensorModel::kinect_qvga());
  /// Frame i with the camera at `azimuth` rad around the table, Kinect noise seeded by `seed`.
  const Frame& render(int index, double azimuth, std::uint64_t seed);
  /// Frame i from anywhere on a view sphere around the table's centre: `distance` m away at
  /// `azimuth` and `elevation` (rad), Kinect noise seeded by `seed`.
  const Frame& render(int index, double azimuth, double elevation, double distance,
                      std::uint64_t seed);
  /// Pose of items[k] in the world (the frames' world_from_camera is in the same frame).
  const Eigen::Isometry3d& item_pose(std::size_t k) const { return item_poses_[k]; }
  /// Instance id of items[k] in the frames.
  std::uint16_t instance_of(std::size_t k) const { return std::uint16_t(first_item_id_ + k); }

 private:
  World world_;
  std::unique_ptr<Caster> caster_;
  NoiseModel noise_;
  SensorModel sensor_;
  Frame frame_;
  std::uint16_t first_item_id_ = 0;
  std::vector<Eigen::Isometry3d> item_poses_;
};

}  // namespace kinsim::harness
