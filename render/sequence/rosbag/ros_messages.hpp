#pragma once
/// A Frame as the ROS messages openni_launch publishes for a Kinect: depth in millimetres,
/// colour, camera info, the registered organized cloud and the tf tree. Part of the bag module
/// (kinsim_rosbag.so): with rosbag_recorder.cpp the only code that includes ROS headers.

#include <cstdint>
#include <string_view>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <tf2_msgs/TFMessage.h>
#include <Eigen/Geometry>

#include "render/frame/frame.hpp"

namespace kinsim::ros_messages {

/// Sequence number and stamp of the frame, in the given tf frame.
std_msgs::Header header(const Frame& frame, std::string_view frame_id);

/// A 16UC1 image (depth in mm with 0 = no return, or labels), little-endian as OpenNI's.
sensor_msgs::Image mono16(const std::vector<std::uint16_t>& pixels, int width, int height,
                          const std_msgs::Header& header);
/// The frame's colour as rgb8.
sensor_msgs::Image rgb8(const Frame& frame, const std_msgs::Header& header);
/// The pinhole model: plumb_bob with zero distortion, R identity, P = [K | 0].
sensor_msgs::CameraInfo camera_info(const SensorModel& sensor, const std_msgs::Header& header);
/// PCL's PointXYZRGB layout (x y z at 0, 4, 8, the packed colour at 16, 32 bytes a point),
/// organized, NaN points where there is no return, so not dense.
sensor_msgs::PointCloud2 xyzrgb_cloud(const Frame& frame, const std_msgs::Header& header);

/// `parent_from_child` as the transform from `parent` to `child`.
geometry_msgs::TransformStamped transform(const Eigen::Isometry3d& parent_from_child,
                                          std::string_view parent, std::string_view child,
                                          const ros::Time& stamp);
/// world -> camera_link (the camera's pose) and world -> each object's name (its true pose).
tf2_msgs::TFMessage moving_frames(const Frame& frame);
/// camera_link -> the depth and rgb frames -> their optical frames, which never move.
tf2_msgs::TFMessage camera_frames(const ros::Time& stamp);

}  // namespace kinsim::ros_messages
