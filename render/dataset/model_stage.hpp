#pragma once
/// One dataset instance standing on the floor, with its Embree scene built once and reused for
/// every view of it (the cost of a view is then one cast, plus noise).

#include <cstdint>
#include <memory>

#include <Eigen/Geometry>

#include "render/cast/caster.hpp"
#include "render/dataset/dataset_plan.hpp"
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

  std::size_t instance() const { return instance_; }
  /// The object's axis-aligned bounds in the world (its pose is the identity).
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }

 private:
  std::size_t instance_ = 0;
  World world_;
  std::unique_ptr<Caster> caster_;
  Eigen::AlignedBox3d bounds_;
};

}  // namespace kinsim
