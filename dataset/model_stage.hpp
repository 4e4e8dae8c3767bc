#pragma once
/// One dataset instance standing on the floor, with its Embree scene built once and reused for
/// every view of it (the cost of a view is then one cast, plus noise).

#include <cstdint>
#include <memory>

#include <Eigen/Geometry>

#include "dataset/dataset_plan.hpp"
#include "dataset/room_layout.hpp"
#include "render/cast/caster.hpp"
#include "render/frame/frame.hpp"
#include "render/noise/noise_model.hpp"
#include "render/scene/world.hpp"

namespace kinsim {

class ModelStage {
 public:
  /// Labels in the frames: the object is instance 1 (class 1), the floor instance 2 (class 2).
  static constexpr std::uint16_t kObjectLabel = 1;
  static constexpr std::uint16_t kFloorLabel = 2;

  /// The object at the origin (its model frame: standing on z = 0), on a floor unless `floor`
  /// is false. The caster runs on one thread: datasets spread views over threads instead.
  ModelStage(const DatasetInstance& instance, bool floor);
  /// The same object inside the spec's room (`room` non-null): walls (label kWallsLabel
  /// after the floor's) and the furniture placed by place_room_furniture (the labels after).
  /// The object alone on its floor is kept too, to tell which pixels the room hides.
  ModelStage(const DatasetInstance& instance, bool floor, const RoomSpec* room,
             const ViewSpec& views, std::uint64_t spec_seed);
  ModelStage(const ModelStage&) = delete;
  ModelStage& operator=(const ModelStage&) = delete;

  /// The optical frame of a camera `distance` m from the object's vertical axis along the
  /// floor, at `azimuth_deg` (0 = in front, +x; counter-clockwise seen from above), `height`
  /// m above the floor, looking at the middle of the object's bounding box.
  Eigen::Isometry3d camera(double azimuth_deg, double distance, double height) const;

  /// Casts the view into `frame` (reusing its storage), then applies `noise` (nullptr: none)
  /// keyed by `seed`. frame.index is 0: a sample is a sequence of one frame.
  void render(const SensorModel& sensor, const Eigen::Isometry3d& world_from_camera,
              const NoiseModel* noise, std::uint64_t seed, Frame& frame) const;

  /// The object alone on its floor, noise-free: its pixels are those the room may hide.
  void render_unoccluded(const SensorModel& sensor, const Eigen::Isometry3d& world_from_camera,
                         Frame& frame) const;

  std::size_t instance() const { return instance_; }
  bool in_room() const { return alone_caster_ != nullptr; }
  std::uint16_t walls_label() const { return walls_label_; }
  /// The room's furniture; piece k has label walls_label() + 1 + k.
  const std::vector<RoomPiece>& furniture() const { return furniture_; }
  /// The dataset's object as the stage places it (instance kObjectLabel).
  const WorldObject& object() const { return world_.objects().front(); }
  /// The object's axis-aligned bounds in the world (its pose is the identity).
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }

 private:
  std::size_t instance_ = 0;
  World world_;
  std::unique_ptr<Caster> caster_;
  Eigen::AlignedBox3d bounds_;
  std::uint16_t walls_label_ = 0;
  std::vector<RoomPiece> furniture_;
  World alone_world_;
  std::unique_ptr<Caster> alone_caster_;
};

}  // namespace kinsim
