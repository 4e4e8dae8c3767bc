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
  const std::string layout = d.value("layout", std::string("kinsim"));
  if (layout != "kinsim" && layout != "bop")
    throw UsageError(file.string() + ": layout \"" + layout + "\" is not one --browse shows");
  return d;
}

std::vector<json> read_manifest(const fs::path& dir) {
  const fs::path file = dir / "manifest.jsonl";
  std::ifstream in(file);
  if (!in)
    throw UsageError(file.string() + ": missing (a sharded run: join its parts with " +
                     "kinsim dataset --merge " + dir.string() + ")");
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

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// The first file of the record that `wanted` accepts. Only a plain relative path inside the
/// folder is taken, so a manifest can never send a read or a write elsewhere.
template <typename Wanted>
std::string listed_file(const json& record, Wanted wanted) {
  for (const json& f : record.value("files", json::array())) {
    const std::string p = f.value("path", std::string());
    const fs::path path(p);
    const bool inside =
        !p.empty() && path.is_relative() &&
        std::none_of(path.begin(), path.end(), [](const fs::path& part) { return part == ".."; });
    if (inside && wanted(p)) return p;
  }
  return {};
}

std::vector<Thumbnail> kinsim_pictures(const fs::path& dir, const json& record,
                                       const SensorModel& sensor) {
  // The organized frame: the listed .pcd that is not the object's cloud.
  const std::string frame = listed_file(record, [](const std::string& p) {
    return ends_with(p, ".pcd") && !ends_with(p, ".object.pcd");
  });
  if (frame.empty()) throw std::runtime_error("no frame .pcd listed");
  return write_sample_thumbnails(dir, frame, sensor);
}

std::vector<Thumbnail> bop_pictures(const fs::path& dir, const json& record,
                                    const SensorModel& sensor) {
  const auto in = [](const char* folder) {
    return [folder](const std::string& p) {
      return p.find(std::string("/") + folder + "/") != std::string::npos && ends_with(p, ".png");
    };
  };
  BopSampleFiles files{listed_file(record, in("depth")), listed_file(record, in("mask_visib")),
                       listed_file(record, in("rgb"))};
  if (files.depth.empty()) throw std::runtime_error("no depth/ image listed");
  double depth_scale = 0.1;  // BOP's mm per value as kinsim writes it
  if (record.contains("bop") && record["bop"].contains("scene_camera"))
    depth_scale = record["bop"]["scene_camera"].value("depth_scale", depth_scale);
  return write_bop_thumbnails(dir, files, depth_scale, sensor);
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
  s += "; " + text(description, "format") + " (" +
       description.value("layout", std::string("kinsim")) + " layout), kinsim " +
       text(description, "kinsim_version");
  return s;
}

/// Every sample's pictures, on `threads`; a sample whose files cannot be read gets none and
/// a line in `problems`.
std::vector<std::vector<Thumbnail>> all_pictures(const fs::path& dir, const json& description,
                                                 const std::vector<json>& records, int threads,
                                                 std::vector<std::string>& problems) {
  const bool bop = description.value("layout", std::string("kinsim")) == "bop";
  const std::map<std::string, SensorModel> sensors = sensor_ranges(description);
  std::vector<std::vector<Thumbnail>> pictures(records.size());
  problems.assign(records.size(), "");
  Progress progress("browse", static_cast<long>(records.size()), "samples");
  std::mutex progress_mutex;
  long done = 0;
  parallel_for(records.size(), threads, [&](std::size_t i) {
    const auto found = sensors.find(text(records[i], "sensor"));
    const SensorModel sensor = found == sensors.end() ? SensorModel{} : found->second;
    try {
      pictures[i] =
          bop ? bop_pictures(dir, records[i], sensor) : kinsim_pictures(dir, records[i], sensor);
    } catch (const std::exception& e) {
      problems[i] = text(records[i], "key") + ": no pictures (" + e.what() + ")";
    }
    const std::lock_guard<std::mutex> lock(progress_mutex);
    progress.step(++done);
  });
  progress.finish();
  return pictures;
}

/// A few warnings name their samples; a folder missing thousands of frames gets a count, not a
/// screenful.
std::size_t warn(const std::vector<std::string>& problems) {
  constexpr std::size_t kNamed = 10;
  std::size_t n = 0;
  for (const std::string& p : problems) {
    if (p.empty()) continue;
    if (++n <= kNamed) std::fprintf(stderr, "kinsim: warning: %s\n", p.c_str());
  }
  if (n > kNamed)
    std::fprintf(stderr, "kinsim: warning: %zu more samples without pictures\n", n - kNamed);
  return n;
}

}  // namespace

BrowseResult write_dataset_browser(const fs::path& dir, int threads) {
  const json description = read_description(dir);
  const std::vector<json> records = read_manifest(dir);
  std::vector<std::string> problems;
  const auto pictures = all_pictures(dir, description, records, threads, problems);
  const std::string name = text(description, "description");
  json data = {{"title", "kinsim dataset: " + (name.empty() ? dir.filename().string() : name)},
               {"summary", summary(description, dir, records.size())},
               {"samples", json::array()}};
  for (std::size_t i = 0; i < records.size(); ++i)
    data["samples"].push_back(page_sample(records[i], pictures[i]));
  write_file_atomic(dir / "index.html", dataset_page_html(data));
  return {records.size(), warn(problems)};
}

}  // namespace kinsim::harness
