#pragma once
/// The BOP files made from a whole manifest, once every sample is in it (at the end of a
/// one-process run, or by `kinsim dataset --merge`): each scene's scene_camera.json,
/// scene_gt.json and scene_gt_info.json, models/models_info.json and the camera files. They
/// depend only on the manifest's lines, so a merged sharded run writes the same bytes as one
/// process. Each is written atomically and only when its bytes change, and listed with its
/// SHA-256 in layout_files.json, which `kinsim dataset --verify` checks.

#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace kinsim::bop {

/// A BOP JSON file as bop_toolkit's save_json writes it: one "key": value line per entry, keys
/// in increasing numeric order, each value with sorted keys and ", " / ": " separators.
std::string bop_json_text(const std::map<std::uint32_t, nlohmann::json>& entries);

/// {"cx", "cy", "depth_scale", "fx", "fy", "height", "width"} of a dataset.json sensor.
nlohmann::json camera_file_entry(const nlohmann::json& sensor);

/// Writes the files from DIR/manifest.jsonl and DIR/dataset.json, then layout_files.json;
/// returns the number of files listed there. Throws std::runtime_error naming the file on a
/// failed write or a manifest line without its BOP entries.
std::size_t write_scene_files(const std::filesystem::path& dir);

}  // namespace kinsim::bop
