#include "render/frame/frame.hpp"

namespace kinsim {

void Frame::reset(const SensorModel& s) {
  sensor = s;
  const std::size_t n = static_cast<std::size_t>(s.pixel_count());
  const Eigen::Vector3f nan3 = Eigen::Vector3f::Constant(kInvalid);
  depth.assign(n, kInvalid);
  gt_depth.assign(n, kInvalid);
  points.assign(n, nan3);
  normals.assign(n, nan3);
  class_id.assign(n, 0);
  instance_id.assign(n, 0);
  rgb.assign(n, Rgb8{0, 0, 0});
  motion.assign(n, 0);
  objects.clear();
}

void Frame::resize(const SensorModel& s) {
  sensor = s;
  const std::size_t n = static_cast<std::size_t>(s.pixel_count());
  depth.resize(n);
  gt_depth.resize(n);
  points.resize(n);
  normals.resize(n);
  class_id.resize(n);
  instance_id.resize(n);
  rgb.resize(n);
  motion.resize(n);
  objects.clear();
}

}  // namespace kinsim
