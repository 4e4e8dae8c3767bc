#pragma once
/// A dataset in the BOP 6D-pose benchmark layout, as bop_toolkit (inout.py) reads it: which
/// BOP ids a sample gets and where its files go.
///
///   models/obj_<obj_id>.ply                   the object in mm, vertex normals and colours
///   models/models_info.json                   per obj_id: diameter, min_x.., size_x.. (mm)
///   camera.json (one sensor; camera_<sensor>.json for each of several)
///   <split>/<scene_id>/rgb/<im_id>.png        8-bit RGB
///   <split>/<scene_id>/depth/<im_id>.png      16-bit, depth in mm = value x depth_scale, 0 = none
///   <split>/<scene_id>/mask/<im_id>_<gt_id>.png        the object rendered alone, 0/255
///   <split>/<scene_id>/mask_visib/<im_id>_<gt_id>.png  its pixels seen in the frame, 0/255
///   <split>/<scene_id>/scene_camera.json, scene_gt.json, scene_gt_info.json
///
/// Ids are written with 6 digits. obj_id = scene_id = the instance's id (1-based, spec order):
/// a scene is one object on its floor (or in its room) seen in every view by every sensor.
/// im_id is the sample's place among its instance's samples (sensor, then distance, then
/// azimuth, the plan's order), 0-based; gt_id is 0, the one annotated object of each image.
/// The split is the model entry's `split:` ("train" when it has none).

#include <cstdint>
#include <string>

#include "dataset/dataset_plan.hpp"
#include "dataset/dataset_spec.hpp"

namespace kinsim::bop {

/// Depth PNG units: depth in mm = value x kDepthScale. 0.1 mm steps reach 6.5535 m, past the
/// Kinect's 4.5 m range; a depth beyond that is written as 0 (no return).
inline constexpr double kDepthScale = 0.1;
inline constexpr const char* kModelsInfo = "models/models_info.json";
inline constexpr const char* kDefaultSplit = "train";

/// Where one sample sits in the BOP layout.
struct ImageId {
  std::string split;
  std::uint32_t scene_id = 0;
  std::uint32_t im_id = 0;
  std::uint32_t obj_id = 0;
};

ImageId image_id(const DatasetSpec& spec, const DatasetPlan& plan, const DatasetSample& sample);

/// A split as a folder name: letters, digits, '_' and '-', not "models"; empty is "train".
std::string split_folder(const std::string& split);

/// Throws SceneError "<spec>:<line>: ..." for a model entry whose split cannot be a BOP split
/// folder, before anything is written.
void check_spec(const DatasetSpec& spec);

/// "000042"
std::string six_digits(std::uint32_t id);
/// "<split>/<scene_id>"
std::string scene_folder(const ImageId& id);
std::string rgb_path(const ImageId& id);
std::string depth_path(const ImageId& id);
std::string mask_path(const ImageId& id, std::uint32_t gt_id);
std::string mask_visib_path(const ImageId& id, std::uint32_t gt_id);
/// "models/obj_<obj_id>.ply"
std::string model_path(std::uint32_t obj_id);

}  // namespace kinsim::bop
