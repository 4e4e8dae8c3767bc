#include "render/sequence/rosbag/ros_messages.hpp"

#include <cstring>
#include <string>

#include "render/io/pcl_rgba.hpp"
#include "render/sequence/openni_frames.hpp"

namespace kinsim::ros_messages {

namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "image and cloud bytes are copied in host order and marked little-endian");

constexpr std::uint32_t kPointStep = 32;  // PCL's PointXYZRGB: x y z, pad, rgb, pad to 32

sensor_msgs::PointField field(const char* name, std::uint32_t offset) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = sensor_msgs::PointField::FLOAT32;
  f.count = 1;
  return f;
}

}  // namespace

std_msgs::Header header(const Frame& frame, std::string_view frame_id) {
  std_msgs::Header h;
  h.seq = static_cast<std::uint32_t>(frame.index);
  h.stamp = ros::Time(frame.time);
  h.frame_id = std::string(frame_id);
  return h;
}

sensor_msgs::Image mono16(const std::vector<std::uint16_t>& pixels, int width, int height,
                          const std_msgs::Header& header) {
  sensor_msgs::Image image;
  image.header = header;
  image.width = static_cast<std::uint32_t>(width);
  image.height = static_cast<std::uint32_t>(height);
  image.encoding = "16UC1";
  image.is_bigendian = 0;
  image.step = image.width * 2;
  image.data.resize(pixels.size() * 2);
  std::memcpy(image.data.data(), pixels.data(), image.data.size());
  return image;
}

sensor_msgs::Image rgb8(const Frame& frame, const std_msgs::Header& header) {
  sensor_msgs::Image image;
  image.header = header;
  image.width = static_cast<std::uint32_t>(frame.width());
  image.height = static_cast<std::uint32_t>(frame.height());
  image.encoding = "rgb8";
  image.is_bigendian = 0;
  image.step = image.width * 3;
  image.data.resize(frame.rgb.size() * 3);
  for (std::size_t i = 0; i < frame.rgb.size(); ++i)
    for (int c = 0; c < 3; ++c) image.data[3 * i + c] = frame.rgb[i][c];
  return image;
}

sensor_msgs::CameraInfo camera_info(const SensorModel& sensor, const std_msgs::Header& header) {
  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = static_cast<std::uint32_t>(sensor.width);
  info.height = static_cast<std::uint32_t>(sensor.height);
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);  // the simulated lens has none
  info.K = {sensor.fx, 0, sensor.cx, 0, sensor.fy, sensor.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {sensor.fx, 0, sensor.cx, 0, 0, sensor.fy, sensor.cy, 0, 0, 0, 1, 0};
  return info;
}

sensor_msgs::PointCloud2 xyzrgb_cloud(const Frame& frame, const std_msgs::Header& header) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header = header;
  cloud.height = static_cast<std::uint32_t>(frame.height());
  cloud.width = static_cast<std::uint32_t>(frame.width());
  cloud.fields = {field("x", 0), field("y", 4), field("z", 8), field("rgb", 16)};
  cloud.is_bigendian = false;
  cloud.point_step = kPointStep;
  cloud.row_step = kPointStep * cloud.width;
  cloud.is_dense = false;  // pixels without a return hold NaN points
  cloud.data.assign(std::size_t{cloud.row_step} * cloud.height, 0);  // padding stays zero
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    std::uint8_t* point = cloud.data.data() + i * kPointStep;
    std::memcpy(point, frame.points[i].data(), 3 * sizeof(float));
    const std::uint32_t rgba = pack_rgba(frame.rgb[i]);
    std::memcpy(point + 16, &rgba, sizeof rgba);
  }
  return cloud;
}

geometry_msgs::TransformStamped transform(const Eigen::Isometry3d& parent_from_child,
                                          std::string_view parent, std::string_view child,
                                          const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = std::string(parent);
  t.child_frame_id = std::string(child);
  const Eigen::Vector3d p = parent_from_child.translation();
  const Eigen::Quaterniond q(parent_from_child.rotation());
  t.transform.translation.x = p.x();
  t.transform.translation.y = p.y();
  t.transform.translation.z = p.z();
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

tf2_msgs::TFMessage moving_frames(const Frame& frame) {
  const ros::Time stamp(frame.time);
  tf2_msgs::TFMessage tf;
  tf.transforms.push_back(transform(openni::world_from_link(frame.world_from_camera),
                                    openni::kWorldFrame, openni::kCameraLink, stamp));
  for (const ObjectPose& o : frame.objects)
    tf.transforms.push_back(transform(o.world_from_object, openni::kWorldFrame, o.name, stamp));
  return tf;
}

tf2_msgs::TFMessage camera_frames(const ros::Time& stamp) {
  using namespace openni;
  const Eigen::Isometry3d same = Eigen::Isometry3d::Identity();  // registered: one camera
  tf2_msgs::TFMessage tf;
  tf.transforms = {transform(same, kCameraLink, kDepthFrame, stamp),
                   transform(link_from_optical(), kDepthFrame, kDepthOpticalFrame, stamp),
                   transform(same, kCameraLink, kRgbFrame, stamp),
                   transform(link_from_optical(), kRgbFrame, kRgbOpticalFrame, stamp)};
  return tf;
}

}  // namespace kinsim::ros_messages
