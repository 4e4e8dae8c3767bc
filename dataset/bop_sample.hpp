#pragma once
/// One dataset sample in the BOP layout: its rgb, depth, mask and mask_visib images, and its
/// entries of scene_camera.json, scene_gt.json and scene_gt_info.json. The entries travel in
/// the sample's manifest line until the scene files are written from the whole manifest.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "dataset/bop_layout.hpp"
#include "dataset/object_silhouette.hpp"
#include "render/frame/frame.hpp"

namespace kinsim::bop {

struct SampleFiles {
  /// {"split", "scene_id", "im_id", "scene_camera": {...}, "scene_gt": [{...}],
  /// "scene_gt_info": [{...}]}, the entries as BOP's files hold them.
  nlohmann::json annotation;
  std::vector<std::pair<std::string, std::string>> files;  ///< relative path, bytes
};

/// The sample's files and entries. `frame` is the sample as rendered (labels: the object is
/// `object_label`), `silhouette` the object alone in the same view, `world_from_object` the
/// object's pose.
SampleFiles sample_files(const ImageId& id, const Frame& frame, std::uint16_t object_label,
                         ObjectSilhouette& silhouette, const Eigen::Isometry3d& world_from_object);

/// A depth in metres as a depth PNG value (kDepthScale units, rounded); 0 for no return or a
/// depth the 16 bits cannot hold.
std::uint16_t depth_value(float depth_m);

/// {"cam_R_...": 9 numbers row-major, "cam_t_...": 3 numbers in mm} of a pose given in metres.
nlohmann::json rotation_json(const Eigen::Isometry3d& pose);
nlohmann::json translation_mm_json(const Eigen::Isometry3d& pose);

}  // namespace kinsim::bop
