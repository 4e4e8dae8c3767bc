#pragma once
/// The virtual sensor: a pinhole depth camera with a structured-light baseline.

#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace kinsim {

/// Intrinsics and range of a depth sensor. Pixel (u, v) with integer u, v looks along
/// ((u - cx) / fx, (v - cy) / fy, 1) in the optical frame (x right, y down, z forward), the
/// convention of OpenNI and PCL's organized clouds.
struct SensorModel {
  std::string name = "kinect-vga";
  int width = 640;
  int height = 480;
  double fx = 580.0;  ///< px; Kinect v1 IR camera (BlenSor, ROS kinect_calibration).
  double fy = 580.0;
  double cx = 319.5;  ///< principal point at the image centre
  double cy = 239.5;
  double baseline = 0.075;  ///< m; IR projector sits at +x of the IR camera.
  double min_range = 0.5;   ///< m; OpenNI's nearest return.
  double max_range = 4.5;   ///< m; beyond, the Kinect's error exceeds ~4 cm (Khoshelham 2012).

  /// 640x480 Kinect v1 depth stream.
  static SensorModel kinect_vga();
  /// 320x240: the VGA sensor binned 2x2, so focal lengths and principal point halve.
  static SensorModel kinect_qvga();
  /// "kinect-vga" or "kinect-qvga"; nullopt otherwise.
  static std::optional<SensorModel> preset(std::string_view name);

  int pixel_count() const { return width * height; }

  /// Direction through pixel (u, v) in the optical frame, scaled so that its z is 1: a hit at
  /// ray parameter t then has depth z = t.
  Eigen::Vector3f ray(float u, float v) const {
    return {static_cast<float>((u - cx) / fx), static_cast<float>((v - cy) / fy), 1.0f};
  }

  /// Empty when the model is usable, else the reason it is not.
  std::string validate() const;
};

}  // namespace kinsim
