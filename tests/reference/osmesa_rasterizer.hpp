#pragma once
/// Depth images of a World rasterized by OpenGL (OSMesa, in software): a reference that shares
/// no code with the Embree caster beyond the scene itself.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "render/scene/world.hpp"
#include "render/sensor/sensor_model.hpp"

namespace kinsim {

class OsmesaRasterizer {
 public:
  /// Clip planes (m). Near is far below any sensor's min_range so that nothing the caster could
  /// see is clipped away; depth comes from a float colour channel, so they cost no precision.
  static constexpr double kNear = 0.05;
  static constexpr double kFar = 20.0;

  /// Creates an offscreen context of the sensor's size; throws std::runtime_error when OSMesa
  /// cannot provide a float colour buffer or compile the depth shader.
  explicit OsmesaRasterizer(const SensorModel& sensor);
  ~OsmesaRasterizer();
  OsmesaRasterizer(const OsmesaRasterizer&) = delete;
  OsmesaRasterizer& operator=(const OsmesaRasterizer&) = delete;

  /// Depth (m along the optical axis) of every part of every object at time t, seen from
  /// world_from_camera (optical frame). Row-major, v = 0 the top row; NaN where nothing is
  /// drawn or the nearest surface lies outside [min_range, max_range], as the caster does.
  std::vector<float> render(const World& world, double t,
                            const Eigen::Isometry3d& world_from_camera);

  const SensorModel& sensor() const;
  /// GL_RENDERER and the depth-buffer bits, for test logs.
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kinsim
