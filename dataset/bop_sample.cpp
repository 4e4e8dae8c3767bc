#include "dataset/bop_sample.hpp"

#include <cmath>
#include <cstdint>

#include "render/io/png_io.hpp"

namespace kinsim::bop {

namespace {

constexpr std::uint32_t kGtId = 0;  ///< the one annotated object of every image
constexpr double kMillimetres = 1000.0;

nlohmann::json box_json(const PixelBox& b) {
  return {b.x, b.y, b.w, b.h};
}

nlohmann::json camera_entry(const SensorModel& s, const Eigen::Isometry3d& world_from_camera) {
  const Eigen::Isometry3d camera_from_world = world_from_camera.inverse();
  return {{"cam_K", {s.fx, 0.0, s.cx, 0.0, s.fy, s.cy, 0.0, 0.0, 1.0}},
          {"cam_R_w2c", rotation_json(camera_from_world)},
          {"cam_t_w2c", translation_mm_json(camera_from_world)},
          {"depth_scale", kDepthScale}};
}

std::vector<std::uint8_t> flat_rgb(const std::vector<Rgb8>& rgb) {
  std::vector<std::uint8_t> out;
  out.reserve(rgb.size() * 3);
  for (const Rgb8& c : rgb) out.insert(out.end(), c.begin(), c.end());
  return out;
}

std::vector<std::uint8_t> to_png_mask(const std::vector<std::uint8_t>& mask) {
  std::vector<std::uint8_t> out(mask.size());
  for (std::size_t i = 0; i < mask.size(); ++i) out[i] = mask[i] ? 255 : 0;
  return out;
}

/// bop_toolkit's calc_gt_info, from exact labels: all = the whole silhouette (the part off the
/// image included), visib = the object's pixels in the frame, valid = the silhouette's pixels
/// in the image with a depth value. The boxes are -1s when nothing is visible, as there.
nlohmann::json gt_info_entry(const Silhouette& all, const std::vector<std::uint8_t>& visib,
                             const std::vector<std::uint16_t>& depth, int width, int height) {
  std::size_t px_valid = 0, px_visib = 0;
  for (std::size_t i = 0; i < visib.size(); ++i) {
    px_valid += all.mask[i] && depth[i] > 0;
    px_visib += visib[i];
  }
  const double fraction =
      all.pixels ? static_cast<double>(px_visib) / static_cast<double>(all.pixels) : 0.0;
  return {{"bbox_obj", box_json(px_visib ? all.box : PixelBox{})},
          {"bbox_visib", box_json(mask_box(visib, width, height))},
          {"px_count_all", all.pixels},
          {"px_count_valid", px_valid},
          {"px_count_visib", px_visib},
          {"visib_fract", fraction}};
}

}  // namespace

std::uint16_t depth_value(float depth_m) {
  if (!std::isfinite(depth_m) || depth_m <= 0) return 0;
  const double value = std::round(static_cast<double>(depth_m) * kMillimetres / kDepthScale);
  return value > 65535.0 ? 0 : static_cast<std::uint16_t>(value);
}

nlohmann::json rotation_json(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = pose.rotation();
  nlohmann::json out = nlohmann::json::array();
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) out.push_back(r(row, col) + 0.0);  // no -0
  return out;
}

nlohmann::json translation_mm_json(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d t = pose.translation() * kMillimetres;
  return {t.x() + 0.0, t.y() + 0.0, t.z() + 0.0};  // no -0
}

SampleFiles sample_files(const ImageId& id, const Frame& frame, std::uint16_t object_label,
                         ObjectSilhouette& silhouette, const Eigen::Isometry3d& world_from_object) {
  const int w = frame.width(), h = frame.height();
  Silhouette all;
  silhouette.render(frame.sensor, frame.world_from_camera, all);
  std::vector<std::uint8_t> visib(frame.size());
  std::vector<std::uint16_t> depth(frame.size());
  for (std::size_t i = 0; i < frame.size(); ++i) {
    visib[i] = all.mask[i] && frame.instance_id[i] == object_label;
    depth[i] = depth_value(frame.depth[i]);
  }
  const Eigen::Isometry3d camera_from_object =
      frame.world_from_camera.inverse() * world_from_object;
  SampleFiles out;
  out.annotation = {{"split", id.split},
                    {"scene_id", id.scene_id},
                    {"im_id", id.im_id},
                    {"scene_camera", camera_entry(frame.sensor, frame.world_from_camera)},
                    {"scene_gt",
                     {{{"cam_R_m2c", rotation_json(camera_from_object)},
                       {"cam_t_m2c", translation_mm_json(camera_from_object)},
                       {"obj_id", id.obj_id}}}},
                    {"scene_gt_info", {gt_info_entry(all, visib, depth, w, h)}}};
  out.files.emplace_back(rgb_path(id), png_rgb8_bytes(w, h, flat_rgb(frame.rgb).data()));
  out.files.emplace_back(depth_path(id), png_gray16_bytes(w, h, depth.data()));
  out.files.emplace_back(mask_path(id, kGtId), png_gray8_bytes(w, h, to_png_mask(all.mask).data()));
  out.files.emplace_back(mask_visib_path(id, kGtId),
                         png_gray8_bytes(w, h, to_png_mask(visib).data()));
  return out;
}

}  // namespace kinsim::bop
