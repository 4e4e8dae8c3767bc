#include "render/sensor/sensor_model.hpp"

#include <cmath>
#include <sstream>

namespace kinsim {

SensorModel SensorModel::kinect_vga() {
  return SensorModel{};
}

SensorModel SensorModel::kinect_qvga() {
  SensorModel s;
  s.name = "kinect-qvga";
  s.width = 320;
  s.height = 240;
  s.fx = s.fy = 290.0;
  // Binning 2x2 maps VGA pixel centres 2u+0.5 onto u, so cx' = (cx - 0.5) / 2 = 159.5.
  s.cx = 159.5;
  s.cy = 119.5;
  return s;
}

std::optional<SensorModel> SensorModel::preset(std::string_view name) {
  if (name == "kinect-vga") return kinect_vga();
  if (name == "kinect-qvga") return kinect_qvga();
  return std::nullopt;
}

std::string SensorModel::validate() const {
  std::ostringstream why;
  if (width <= 0 || height <= 0)
    why << "resolution must be positive, got " << width << "x" << height;
  else if (!(fx > 0) || !(fy > 0) || !std::isfinite(fx) || !std::isfinite(fy))
    why << "focal lengths must be positive, got fx=" << fx << " fy=" << fy;
  else if (!std::isfinite(cx) || !std::isfinite(cy))
    why << "principal point must be finite";
  else if (!(baseline >= 0) || !std::isfinite(baseline))
    why << "baseline must be >= 0, got " << baseline;
  else if (!(min_range >= 0) || !(max_range > min_range) || !std::isfinite(max_range))
    why << "range must satisfy 0 <= min_range < max_range, got " << min_range << ".." << max_range;
  return why.str();
}

}  // namespace kinsim
