#pragma once
/// Embree ray casting of a World through a SensorModel: coherent 16-ray packets over 4x4
/// screen tiles, spread over threads by rows of tiles.

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "render/frame/frame.hpp"
#include "render/scene/world.hpp"

namespace kinsim {

/// How moving objects reach Embree each frame (`kinsim bench render` compares them).
enum class CastStrategy {
  /// One prototype BVH per mesh, instanced per object; a frame only rewrites transforms and
  /// rebuilds the tiny top-level BVH.
  kInstanced,
  /// All triangles in world coordinates in one BVH; moving objects' vertices are rewritten
  /// and their BVH refitted each frame. One BVH level less per ray.
  kFlattened,
};

const char* cast_strategy_name(CastStrategy s);

struct CastOptions {
  int threads = 0;  ///< 0: all hardware threads
  CastStrategy strategy = CastStrategy::kInstanced;
};

/// What the ground-truth motion mask is made of (see Frame::motion): the previous frame's
/// instance ids and which objects moved since. The cast fills the mask in the same pass as the
/// labels.
struct MotionReference {
  const std::uint16_t* previous_instance_id = nullptr;  ///< per pixel, row-major
  const std::uint8_t* moved = nullptr;  ///< per object (instance id - 1): 1 where it moved
};

class Caster {
 public:
  Caster(const World& world, CastOptions options = {});
  ~Caster();
  Caster(const Caster&) = delete;
  Caster& operator=(const Caster&) = delete;

  /// Places every object at its pose at time t (seconds) and commits the Embree scene.
  void update(double t);

  /// Casts one ray per pixel from the camera and fills the frame's noise-free arrays:
  /// gt_depth and depth (equal), points, normals, class and instance ids, colours, and the
  /// motion mask (all 0 without `motion`). Surfaces
  /// nearer than min_range or farther than max_range return no depth but keep their labels.
  /// With `jitter` (one (du, dv) per pixel, in pixels), pixel (u, v) samples the scene along
  /// the ray through (u + du, v + dv) instead: the lateral noise of a structured-light sensor.
  /// Depth stays the z of the hit; points are the hit in the optical frame.
  void cast(const SensorModel& sensor, const Eigen::Isometry3d& world_from_camera, Frame& frame,
            const std::vector<Eigen::Vector2f>* jitter = nullptr,
            const MotionReference* motion = nullptr) const;

  /// For each i with valid[i], whether the segment from from[i] to to[i] (world frame) is
  /// blocked by any surface. Runs in 16-ray packets.
  void occluded(const std::vector<Eigen::Vector3f>& from, const std::vector<Eigen::Vector3f>& to,
                const std::vector<std::uint8_t>& valid, std::vector<std::uint8_t>& blocked) const;

  /// Shadows of a point light or projector at `target` (optical frame of world_from_camera):
  /// for each pixel i of a width x height image with lit[i] set, whether the segment from
  /// points[i] (the pixel's hit, optical frame) to the target is blocked; blocked pixels get
  /// lit[i] = 0. Traced as occluded() traces, in 16-ray packets over 4x4 tiles, as coherent as
  /// the camera's own rays.
  void occluded_towards(const Eigen::Isometry3d& world_from_camera, const Eigen::Vector3f& target,
                        int width, int height, const std::vector<Eigen::Vector3f>& points,
                        std::vector<std::uint8_t>& lit) const;

  /// The committed Embree scene (an RTCScene), for benchmarks that trace it directly.
  void* embree_scene() const;
  int threads() const;
  /// The world it casts.
  const World& world() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kinsim
