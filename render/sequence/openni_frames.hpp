#pragma once
/// The names and frames of the ROS bag layout, as openni_launch publishes a Kinect: topics,
/// tf frame ids and the rotation between a camera's body frame and its optical frame. Plain
/// Eigen, no ROS, so the layout's checks and tests need no ROS headers.

#include <array>
#include <string_view>

#include <Eigen/Geometry>

namespace kinsim::openni {

// tf frame ids. kinsim's depth and colour come from one registered camera, so each pair of
// openni_launch's depth and rgb frames coincides.
inline constexpr std::string_view kWorldFrame = "world";
inline constexpr std::string_view kCameraLink = "camera_link";
inline constexpr std::string_view kDepthFrame = "camera_depth_frame";
inline constexpr std::string_view kDepthOpticalFrame = "camera_depth_optical_frame";
inline constexpr std::string_view kRgbFrame = "camera_rgb_frame";
inline constexpr std::string_view kRgbOpticalFrame = "camera_rgb_optical_frame";

/// The camera's frames; with kWorldFrame the ids no scene object may take.
inline constexpr std::array<std::string_view, 5> kCameraFrames = {
    kCameraLink, kDepthFrame, kDepthOpticalFrame, kRgbFrame, kRgbOpticalFrame};

inline constexpr std::string_view kDepthImageTopic = "/camera/depth/image_raw";
inline constexpr std::string_view kDepthInfoTopic = "/camera/depth/camera_info";
inline constexpr std::string_view kRgbImageTopic = "/camera/rgb/image_color";
inline constexpr std::string_view kRgbInfoTopic = "/camera/rgb/camera_info";
inline constexpr std::string_view kPointsTopic = "/camera/depth_registered/points";
inline constexpr std::string_view kTfTopic = "/tf";
inline constexpr std::string_view kTfStaticTopic = "/tf_static";
inline constexpr std::string_view kClassLabelTopic = "/kinsim/labels/class";
inline constexpr std::string_view kInstanceLabelTopic = "/kinsim/labels/instance";
inline constexpr std::array<std::string_view, 9> kTopics = {
    kDepthImageTopic, kDepthInfoTopic, kRgbImageTopic,   kRgbInfoTopic,      kPointsTopic,
    kTfTopic,         kTfStaticTopic,  kClassLabelTopic, kInstanceLabelTopic};

/// The optical frame (z forward, x right, y down) in the camera's body frame (REP-103: x
/// forward, y left, z up): optical x is body -y, optical y is body -z, optical z is body x.
/// openni_launch publishes the same rotation as yaw -pi/2, roll -pi/2.
inline Eigen::Isometry3d link_from_optical() {
  Eigen::Matrix3d r;
  r.col(0) = -Eigen::Vector3d::UnitY();
  r.col(1) = -Eigen::Vector3d::UnitZ();
  r.col(2) = Eigen::Vector3d::UnitX();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  return pose;
}

/// The camera body's pose in the world, from the optical frame's (what Frame carries).
inline Eigen::Isometry3d world_from_link(const Eigen::Isometry3d& world_from_optical) {
  return world_from_optical * link_from_optical().inverse();
}

}  // namespace kinsim::openni
