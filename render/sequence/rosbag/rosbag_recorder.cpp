/// The bag module's recorder: each frame's messages on openni_launch's topics, in one
/// uncompressed ROS 1 bag whose bytes depend only on the frames (no wall-clock time is read).

#include <rosbag/bag.h>

#include <algorithm>
#include <string>

#include "render/sequence/bag_recorder.hpp"
#include "render/sequence/depth_units.hpp"
#include "render/sequence/openni_frames.hpp"
#include "render/sequence/rosbag/ros_messages.hpp"

namespace kinsim {

namespace {

/// A bag cannot hold a record at time 0 (rosbag's TIME_MIN is 1 ns), which is frame 0's
/// stamp: its records go in at 1 ns, while the messages' header stamps stay frame / fps.
ros::Time record_time(const ros::Time& stamp) {
  return std::max(stamp, ros::TIME_MIN);
}

class RosbagRecorder final : public BagRecorder {
 public:
  explicit RosbagRecorder(const std::string& file) {
    bag_.open(file, rosbag::bagmode::Write);
    bag_.setCompression(rosbag::compression::Uncompressed);  // as `rosbag record` by default
  }

  void write(const Frame& frame) override {
    const ros::Time at = record_time(ros::Time(frame.time));
    if (!camera_frames_written_) {
      // Once, latched, as tf2's static_transform_publisher sends them for openni_launch.
      const tf2_msgs::TFMessage tf = ros_messages::camera_frames(ros::Time(frame.time));
      bag_.write(std::string(openni::kTfStaticTopic), at, tf, latched_connection(tf));
      camera_frames_written_ = true;
    }
    write_depth_camera(frame, at);
    write_rgb_camera(frame, at);
    put(openni::kTfTopic, at, ros_messages::moving_frames(frame));
  }

  void close() override { bag_.close(); }

 private:
  /// The connection header `rosbag record` stores for a latched topic: `rosbag play` then
  /// latches it too, so subscribers that start late still get the message.
  template <class Message>
  static boost::shared_ptr<ros::M_string> latched_connection(const Message& message) {
    auto header = boost::make_shared<ros::M_string>();
    (*header)["type"] = ros::message_traits::datatype(message);
    (*header)["md5sum"] = ros::message_traits::md5sum(message);
    (*header)["message_definition"] = ros::message_traits::definition(message);
    (*header)["callerid"] = "/kinsim";
    (*header)["latching"] = "1";
    return header;
  }

  template <class Message>
  void put(std::string_view topic, const ros::Time& at, const Message& message) {
    bag_.write(std::string(topic), at, message);
  }

  /// Depth and the labels, which are images of the depth camera.
  void write_depth_camera(const Frame& f, const ros::Time& at) {
    const std_msgs::Header h = ros_messages::header(f, openni::kDepthOpticalFrame);
    const int w = f.width(), hgt = f.height();
    put(openni::kDepthImageTopic, at,
        ros_messages::mono16(depth_units(f.depth, 1000.0), w, hgt, h));
    put(openni::kDepthInfoTopic, at, ros_messages::camera_info(f.sensor, h));
    put(openni::kClassLabelTopic, at, ros_messages::mono16(f.class_id, w, hgt, h));
    put(openni::kInstanceLabelTopic, at, ros_messages::mono16(f.instance_id, w, hgt, h));
  }

  /// Colour and the registered cloud, which openni_launch gives in the rgb optical frame.
  void write_rgb_camera(const Frame& f, const ros::Time& at) {
    const std_msgs::Header h = ros_messages::header(f, openni::kRgbOpticalFrame);
    put(openni::kRgbImageTopic, at, ros_messages::rgb8(f, h));
    put(openni::kRgbInfoTopic, at, ros_messages::camera_info(f.sensor, h));
    put(openni::kPointsTopic, at, ros_messages::xyzrgb_cloud(f, h));
  }

  rosbag::Bag bag_;
  bool camera_frames_written_ = false;
};

}  // namespace

}  // namespace kinsim

/// The entry point load_bag_module() looks up. rosbag's errors are std::runtime_errors.
extern "C" kinsim::BagRecorder* kinsim_rosbag_recorder_open(const char* file) {
  return new kinsim::RosbagRecorder(file);
}
