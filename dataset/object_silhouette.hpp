#pragma once
/// The dataset object rendered alone (no floor, no room, nothing in front of it): the full
/// silhouette behind BOP's mask/ images and bbox_obj.

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "render/cast/caster.hpp"
#include "render/frame/frame.hpp"
#include "render/scene/world.hpp"

namespace kinsim::bop {

/// [x, y, w, h] of a pixel set, in pixels; all -1 when the set is empty.
struct PixelBox {
  int x = -1, y = -1, w = -1, h = -1;
  bool empty() const { return w < 0; }
};

/// The box of the non-zero pixels of a row-major mask; `x0`, `y0` shift it (a canvas whose
/// pixel (x0, y0) is the image's (0, 0)).
PixelBox mask_box(const std::vector<std::uint8_t>& mask, int width, int height, int x0 = 0,
                  int y0 = 0);

/// The object alone in one view.
struct Silhouette {
  std::vector<std::uint8_t> mask;  ///< 1 = the object, row-major, the sensor's size
  PixelBox box;                    ///< the whole silhouette's, the part off the image included
  std::size_t pixels = 0;          ///< the whole silhouette's, the part off the image included
};

class ObjectSilhouette {
 public:
  explicit ObjectSilhouette(const WorldObject& object);
  ObjectSilhouette(const ObjectSilhouette&) = delete;
  ObjectSilhouette& operator=(const ObjectSilhouette&) = delete;

  /// When the object runs off the image, it is cast again on a canvas three times as wide and
  /// high around it (as bop_toolkit renders bbox_obj and px_count_all), so the box and the
  /// count cover the cut part too.
  void render(const SensorModel& sensor, const Eigen::Isometry3d& world_from_camera,
              Silhouette& out);

 private:
  World world_;
  std::unique_ptr<Caster> caster_;
  Frame frame_;
  std::vector<std::uint8_t> whole_;  ///< the canvas's mask
};

}  // namespace kinsim::bop
