#include "dataset/bop_layout.hpp"

#include <cctype>
#include <cstdio>

#include "render/scene/scene_spec.hpp"

namespace kinsim::bop {

namespace {

bool plain_split(const std::string& split) {
  if (split.empty() || split == "models" || split.size() > 64) return false;
  for (char c : split)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

}  // namespace

ImageId image_id(const DatasetSpec& spec, const DatasetPlan& plan, const DatasetSample& sample) {
  const DatasetInstance& instance = plan.instances[sample.instance];
  const std::size_t per_instance = spec.sensors.size() * spec.views.count();
  ImageId id;
  id.split = split_folder(instance.split);
  id.scene_id = instance.instance_id;
  id.obj_id = instance.instance_id;
  id.im_id = static_cast<std::uint32_t>(sample.index % per_instance);
  return id;
}

std::string split_folder(const std::string& split) {
  return split.empty() ? kDefaultSplit : split;
}

void check_spec(const DatasetSpec& spec) {
  for (const ModelEntry& e : spec.models) {
    if (e.split.empty() || plain_split(e.split)) continue;
    throw SceneError(spec.file + ":" + std::to_string(e.line) + ": split '" + e.split +
                     "' cannot be a BOP split folder (letters, digits, '_' and '-', not "
                     "'models')");
  }
}

std::string six_digits(std::uint32_t id) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%06u", id);
  return buf;
}

std::string scene_folder(const ImageId& id) {
  return id.split + "/" + six_digits(id.scene_id);
}

std::string rgb_path(const ImageId& id) {
  return scene_folder(id) + "/rgb/" + six_digits(id.im_id) + ".png";
}

std::string depth_path(const ImageId& id) {
  return scene_folder(id) + "/depth/" + six_digits(id.im_id) + ".png";
}

std::string mask_path(const ImageId& id, std::uint32_t gt_id) {
  return scene_folder(id) + "/mask/" + six_digits(id.im_id) + "_" + six_digits(gt_id) + ".png";
}

std::string mask_visib_path(const ImageId& id, std::uint32_t gt_id) {
  return scene_folder(id) + "/mask_visib/" + six_digits(id.im_id) + "_" + six_digits(gt_id) +
         ".png";
}

std::string model_path(std::uint32_t obj_id) {
  return "models/obj_" + six_digits(obj_id) + ".ply";
}

}  // namespace kinsim::bop
