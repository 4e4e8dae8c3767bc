#include "recognition/global/vfh_view_database.hpp"

#include <algorithm>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/json_count.hpp"

namespace kinsim::recognition {

using nlohmann::json;

static_assert(sizeof(float) == 4, "features are stored as float32");

void VfhViewDatabase::add(ViewRecord record, const core::VfhSignature& signature) {
  int label = class_index(record.class_name);
  if (label < 0) {
    label = static_cast<int>(classes_.size());
    classes_.push_back(record.class_name);
  }
  labels_.push_back(label);
  features_.push_back(signature.begin(), signature.end());
  records_.push_back(std::move(record));
}

int VfhViewDatabase::class_index(const std::string& name) const {
  const auto it = std::find(classes_.begin(), classes_.end(), name);
  return it == classes_.end() ? -1 : static_cast<int>(it - classes_.begin());
}

std::string VfhViewDatabase::records_jsonl() const {
  std::string out;
  for (const ViewRecord& r : records_) {
    const json j = {{"class", r.class_name},
                    {"instance", r.instance},
                    {"sample", r.sample},
                    {"sensor", r.sensor},
                    {"azimuth_deg", r.azimuth_deg},
                    {"distance", r.distance},
                    {"object_in_camera", r.object_in_camera},
                    {"points", r.points}};
    json with_extent = j;
    if (r.extent) with_extent["extent"] = r.extent->figures();
    if (r.profile) with_extent["profile"] = r.profile->figures();
    out += with_extent.dump() + "\n";
  }
  return out;
}

std::string VfhViewDatabase::features_bytes() const {
  // x86-64 and every platform kinsim builds on are little-endian: the bytes are the floats.
  std::string out(features_.values.size() * sizeof(float), '\0');
  std::memcpy(out.data(), features_.values.data(), out.size());
  return out;
}

VfhViewDatabase VfhViewDatabase::from_parts(const std::string& records_jsonl,
                                            const std::string& features_bytes) {
  VfhViewDatabase db;
  const std::size_t dims = db.features_.dims;
  std::istringstream in(records_jsonl);
  std::string line;
  std::vector<ViewRecord> records;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    try {
      const json j = json::parse(line);
      ViewRecord r;
      r.class_name = j.at("class").get<std::string>();
      r.instance = j.at("instance").get<std::string>();
      r.sample = j.at("sample").get<std::string>();
      r.sensor = j.at("sensor").get<std::string>();
      r.azimuth_deg = j.at("azimuth_deg").get<double>();
      r.distance = j.at("distance").get<double>();
      r.object_in_camera = j.at("object_in_camera").get<std::array<double, 7>>();
      r.points = json_count(j.at("points"), "points");
      if (j.contains("extent")) {
        const auto e = j.at("extent").get<std::array<float, kViewExtentFigures>>();
        r.extent = ViewExtent{e[0], e[1], e[2]};
      }
      if (j.contains("profile")) {
        const auto f = j.at("profile").get<std::array<float, kHeightProfileFigures>>();
        HeightProfile h;
        std::copy(f.begin(), f.begin() + kHeightBands, h.share.begin());
        std::copy(f.begin() + kHeightBands, f.end(), h.width.begin());
        r.profile = h;
      }
      records.push_back(std::move(r));
    } catch (const json::exception& e) {
      throw std::runtime_error("view record " + std::to_string(n) + ": " + e.what());
    }
  }
  if (features_bytes.size() != records.size() * dims * sizeof(float))
    throw std::runtime_error("the features hold " + std::to_string(features_bytes.size()) +
                             " bytes, " + std::to_string(records.size()) + " views need " +
                             std::to_string(records.size() * dims * sizeof(float)));
  for (std::size_t i = 0; i < records.size(); ++i) {
    core::VfhSignature s;
    std::memcpy(s.data(), features_bytes.data() + i * dims * sizeof(float), dims * sizeof(float));
    db.add(std::move(records[i]), s);
  }
  return db;
}

}  // namespace kinsim::recognition
