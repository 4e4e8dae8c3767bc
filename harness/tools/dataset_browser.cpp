#include "harness/tools/dataset_browser.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/parallel.hpp"
#include "harness/progress.hpp"
#include "harness/tools/dataset_page.hpp"
#include "harness/tools/sample_thumbnails.hpp"
#include "harness/usage.hpp"

namespace kinsim::harness {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json read_description(const fs::path& dir) {
  const fs::path file = dir / "dataset.json";
  std::ifstream in(file);
  if (!in) throw UsageError(dir.string() + ": not a kinsim dataset (no dataset.json)");
  json d = json::parse(in, nullptr, false);
  if (d.is_discarded() || !d.is_object() ||
      d.value("format", std::string()).rfind("kinsim-dataset", 0) != 0)
    throw UsageError(file.string() + ": not a kinsim dataset description");
  if (d.value("layout", std::string("kinsim")) != "kinsim")
    throw UsageError(dir.string() + ": a dataset in the " + d["layout"].get<std::string>() +
                     " layout; --browse shows kinsim's own layout (bop_toolkit's "
                     "vis_gt_poses.py draws BOP folders)");
  return d;
}

std::vector<json> read_manifest(const fs::path& dir) {
  const fs::path file = dir / "manifest.jsonl";
  std::ifstream in(file);
  if (!in)
    throw UsageError(file.string() +
                     ": missing (a sharded run: join its parts with kinsim "
                     "dataset --merge " +
                     dir.string() + ")");
  std::vector<json> records;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    json r = json::parse(line, nullptr, false);
    if (r.is_discarded() || !r.is_object())
      throw UsageError(file.string() + ":" + std::to_string(n) + ": malformed record");
    records.push_back(std::move(r));
  }
  return records;
}

/// Each sensor of the description by name: the depth colour map spans its range.
std::map<std::string, SensorModel> sensor_ranges(const json& description) {
  std::map<std::string, SensorModel> out;
  for (const json& s : description.value("sensors", json::array())) {
    SensorModel m;
    m.min_range = s.value("min_range", m.min_range);
    m.max_range = s.value("max_range", m.max_range);
    out[s.value("name", std::string())] = m;
  }
  return out;
}

/// The organized frame's path: the listed .pcd that is not the object's cloud. Only a plain
/// relative path inside the folder is taken, so a manifest can never send a write elsewhere.
std::string frame_file(const json& record) {
  for (const json& f : record.value("files", json::array())) {
    const std::string p = f.value("path", std::string());
    const fs::path path(p);
    const bool inside =
        !p.empty() && path.is_relative() &&
        std::none_of(path.begin(), path.end(), [](const fs::path& part) { return part == ".."; });
    const bool frame = p.size() > 4 && p.compare(p.size() - 4, 4, ".pcd") == 0 &&
                       p.find(".object.pcd") == std::string::npos;
    if (inside && frame) return p;
  }
  return {};
}

std::string text(const json& record, const char* key) {
  const auto it = record.find(key);
  if (it == record.end()) return "";
  return it->is_string() ? it->get<std::string>() : it->dump();
}

json page_sample(const json& record, const std::vector<Thumbnail>& pictures) {
  json s = {{"key", text(record, "key")},     {"class", text(record, "class")},
            {"split", text(record, "split")}, {"sensor", text(record, "sensor")},
            {"pictures", json::array()},      {"record", record}};
  for (const Thumbnail& t : pictures) s["pictures"].push_back({{"what", t.what}, {"path", t.path}});
  return s;
}

std::string summary(const json& description, const fs::path& dir, std::size_t samples) {
  std::string s = std::to_string(samples) + " samples in " + dir.string();
  std::string classes;
  for (const json& c : description.value("classes", json::array()))
    classes += (classes.empty() ? "" : ", ") + c.value("name", std::string());
  if (!classes.empty()) s += "; classes: " + classes;
  s += "; " + text(description, "format") + ", kinsim " + text(description, "kinsim_version");
  return s;
}

}  // namespace

BrowseResult write_dataset_browser(const fs::path& dir, int threads) {
  const json description = read_description(dir);
  const std::vector<json> records = read_manifest(dir);
  const std::map<std::string, SensorModel> sensors = sensor_ranges(description);
  std::vector<std::vector<Thumbnail>> pictures(records.size());
  std::vector<std::string> problems(records.size());
  Progress progress("browse", static_cast<long>(records.size()), "samples");
  std::mutex progress_mutex;
  long done = 0;
  parallel_for(records.size(), threads, [&](std::size_t i) {
    const std::string frame = frame_file(records[i]);
    const auto sensor = sensors.find(text(records[i], "sensor"));
    try {
      if (frame.empty()) throw std::runtime_error("no frame .pcd listed");
      pictures[i] = write_sample_thumbnails(
          dir, frame, sensor == sensors.end() ? SensorModel{} : sensor->second);
    } catch (const std::exception& e) {
      problems[i] = text(records[i], "key") + ": no pictures (" + e.what() + ")";
    }
    const std::lock_guard<std::mutex> lock(progress_mutex);
    progress.step(++done);
  });
  progress.finish();
  BrowseResult result;
  result.samples = records.size();
  json data = {{"title", "kinsim dataset: " + text(description, "description")},
               {"summary", summary(description, dir, records.size())},
               {"samples", json::array()}};
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (!problems[i].empty()) {
      std::fprintf(stderr, "kinsim: warning: %s\n", problems[i].c_str());
      ++result.without_pictures;
    }
    data["samples"].push_back(page_sample(records[i], pictures[i]));
  }
  write_file_atomic(dir / "index.html", dataset_page_html(data));
  return result;
}

}  // namespace kinsim::harness
