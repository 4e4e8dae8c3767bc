#include "dataset/bop_scene_files.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "common/atomic_file.hpp"
#include "dataset/bop_layout.hpp"
#include "dataset/dataset_manifest.hpp"
#include "render/io/sha256.hpp"

namespace kinsim::bop {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Entries = std::vector<std::pair<std::string, json>>;

/// json.dumps(value, sort_keys=True): nlohmann keeps object keys sorted already.
std::string python_style(const json& value) {
  if (value.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? ", " : "") + python_style(value[i]);
    return out + "]";
  }
  if (value.is_object()) {
    std::string out = "{";
    bool first = true;
    for (const auto& [key, item] : value.items()) {
      out += (first ? "" : ", ") + json(key).dump() + ": " + python_style(item);
      first = false;
    }
    return out + "}";
  }
  return value.dump();
}

std::string json_lines(const Entries& entries) {
  std::string out = "{\n";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    out += "  " + json(entries[i].first).dump() + ": " + python_style(entries[i].second);
    out += i + 1 < entries.size() ? ",\n" : "\n";
  }
  return out + "}";
}

/// One scene's entries per im_id, as its three files hold them.
struct SceneEntries {
  std::map<std::uint32_t, json> camera, gt, gt_info;
};

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

json read_description(const fs::path& dir) {
  const fs::path file = dir / dataset_layout::kDescription;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": missing");
  return json::parse(in);
}

/// Writes the file unless it already holds exactly these bytes (a resumed run keeps it).
void write_if_changed(const fs::path& file, const std::string& bytes) {
  std::error_code ec;
  if (fs::file_size(file, ec) == bytes.size() && !ec && slurp(file) == bytes) return;
  write_file_atomic(file, bytes);
}

std::vector<std::pair<std::string, std::string>> camera_files(const json& description) {
  std::vector<std::pair<std::string, std::string>> out;
  const json& sensors = description.at("sensors");
  for (const json& s : sensors) {
    const json camera = camera_file_entry(s);
    Entries entries;
    for (const auto& [key, value] : camera.items()) entries.emplace_back(key, value);
    const std::string name =
        sensors.size() == 1 ? "camera.json" : "camera_" + s.at("name").get<std::string>() + ".json";
    out.emplace_back(name, json_lines(entries));
  }
  return out;
}

}  // namespace

std::string bop_json_text(const std::map<std::uint32_t, json>& entries) {
  Entries lines;
  for (const auto& [id, value] : entries) lines.emplace_back(std::to_string(id), value);
  return json_lines(lines);
}

json camera_file_entry(const json& sensor) {
  return {{"cx", sensor.at("cx")},      {"cy", sensor.at("cy")}, {"depth_scale", kDepthScale},
          {"fx", sensor.at("fx")},      {"fy", sensor.at("fy")}, {"height", sensor.at("height")},
          {"width", sensor.at("width")}};
}

std::size_t write_scene_files(const fs::path& dir) {
  const fs::path manifest = dir / dataset_layout::kManifest;
  std::vector<std::string> malformed;
  const std::vector<ManifestRecord> records = read_manifest(manifest, &malformed);
  if (!malformed.empty()) throw std::runtime_error(malformed.front());
  std::map<std::string, SceneEntries> scenes;
  std::map<std::uint32_t, json> models_info;
  for (const ManifestRecord& r : records) {
    const json line = json::parse(r.line);
    if (!line.contains("bop"))
      throw std::runtime_error(manifest.string() + ": sample " + r.key + " has no BOP entries");
    const json& b = line["bop"];
    ImageId id;
    id.split = b.at("split").get<std::string>();
    id.scene_id = b.at("scene_id").get<std::uint32_t>();
    const auto im_id = b.at("im_id").get<std::uint32_t>();
    SceneEntries& scene = scenes[scene_folder(id)];
    scene.camera[im_id] = b.at("scene_camera");
    scene.gt[im_id] = b.at("scene_gt");
    scene.gt_info[im_id] = b.at("scene_gt_info");
    if (b.contains("model_info"))
      models_info[b["scene_gt"][0].at("obj_id").get<std::uint32_t>()] = b["model_info"];
  }
  std::vector<std::pair<std::string, std::string>> files = camera_files(read_description(dir));
  files.emplace_back(kModelsInfo, bop_json_text(models_info));
  for (const auto& [folder, scene] : scenes) {
    files.emplace_back(folder + "/scene_camera.json", bop_json_text(scene.camera));
    files.emplace_back(folder + "/scene_gt.json", bop_json_text(scene.gt));
    files.emplace_back(folder + "/scene_gt_info.json", bop_json_text(scene.gt_info));
  }
  json index = json::array();
  for (const auto& [path, bytes] : files) {
    write_if_changed(dir / path, bytes);
    index.push_back({{"path", path}, {"sha256", sha256_hex(bytes)}, {"bytes", bytes.size()}});
  }
  write_if_changed(dir / dataset_layout::kLayoutFiles, json{{"files", index}}.dump(1) + "\n");
  return files.size();
}

}  // namespace kinsim::bop
