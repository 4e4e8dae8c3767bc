#pragma once
/// The tabletop experiment's renders (KTH §5.2): CAD views of one household object alone,
/// noise-free, from a view sphere (training), and a furnished table with objects seen by a
/// slowly moving Kinect with its noise (testing).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/cloud/organized_cloud.hpp"
#include "render/cast/caster.hpp"
#include "render/frame/frame.hpp"
#include "render/noise/noise_model.hpp"
#include "render/scene/world.hpp"

namespace kinsim::cli {

/// An object on the table: generator name (meshes/procedural household objects), seed, and
/// where it stands in the table's frame (x away from the camera's start, y left, on the top).
struct TableItem {
  std::string name;
  std::uint64_t seed = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double yaw = 0;  ///< rad about the vertical
};

/// The frame's points as the core sees them.
core::OrganizedCloud frame_cloud(const Frame& frame);

/// One object alone in an empty world, cast from any viewpoint, without noise.
class CadViewRig {
 public:
  CadViewRig(const std::string& name, std::uint64_t seed, int threads);
  /// The view from `distance` metres at azimuth and elevation (rad) around the model's centre.
  const Frame& render(double azimuth, double elevation, double distance);
  /// The same view with the Kinect's noise (seeded by `seed` and the view's number `index`).
  const Frame& render_noisy(double azimuth, double elevation, double distance, std::uint64_t seed,
                            int index);
  /// Pose of the optical frame in the object's frame for the last render.
  const Eigen::Isometry3d& object_from_camera() const { return frame_.world_from_camera; }

 private:
  void cast(double azimuth, double elevation, double distance);
  World world_;
  std::unique_ptr<Caster> caster_;
  NoiseModel noise_;
  Eigen::Vector3d centre_;
  Frame frame_;
};

/// A table (top 1.2 x 0.8 m at 0.74 m) with a floor and a wall behind it, the items on it, seen
/// from `radius` m away at `height` m, the camera circling the table at azimuth(i) looking at
/// its centre.
class TableRig {
 public:
  TableRig(const std::vector<TableItem>& items, int threads);
  /// Frame i with the camera at `azimuth` rad around the table, Kinect noise seeded by `seed`.
  const Frame& render(int index, double azimuth, std::uint64_t seed);
  /// Instance id of items[k] in the frames.
  std::uint16_t instance_of(std::size_t k) const { return std::uint16_t(first_item_id_ + k); }

 private:
  World world_;
  std::unique_ptr<Caster> caster_;
  NoiseModel noise_;
  Frame frame_;
  std::uint16_t first_item_id_ = 0;
};

}  // namespace kinsim::cli
