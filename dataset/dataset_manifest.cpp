#include "dataset/dataset_manifest.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/json_count.hpp"
#include "dataset/bop_scene_files.hpp"
#include "dataset/folder_paths.hpp"

#include "common/atomic_file.hpp"
#include "common/parallel.hpp"
#include "render/io/sha256.hpp"

namespace kinsim {

namespace fs = std::filesystem;

std::string dataset_layout::shard_file(int shard, int num_shards) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "shard-%04d-of-%04d.jsonl", shard, num_shards);
  return buf;
}

ManifestRecord parse_manifest_line(const std::string& line) {
  const nlohmann::json j = nlohmann::json::parse(line);  // throws on malformed text
  ManifestRecord r;
  r.index = json_count(j.at("index"), "index");
  r.key = j.at("key").get<std::string>();
  for (const auto& f : j.at("files")) {
    const std::string path = f.at("path").get<std::string>();
    if (!path_inside_folder(path)) throw std::runtime_error("a path outside the dataset folder");
    r.files.push_back(
        {path, f.at("sha256").get<std::string>(), json_count(f.at("bytes"), "bytes")});
  }
  r.line = line;
  return r;
}

std::vector<ManifestRecord> read_manifest(const fs::path& file,
                                          std::vector<std::string>* malformed) {
  std::vector<ManifestRecord> out;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      out.push_back(parse_manifest_line(line));
    } catch (const std::exception& e) {
      const std::string why = dynamic_cast<const nlohmann::json::exception*>(&e) ? "" : e.what();
      if (malformed)
        malformed->push_back(file.string() + ":" + std::to_string(number) + ": malformed record" +
                             (why.empty() ? "" : " (" + why + ")"));
    }
  }
  return out;
}

bool check_record_files(const fs::path& dir, const ManifestRecord& record,
                        std::vector<std::string>* problems) {
  bool ok = true;
  for (const ManifestFile& f : record.files) {
    const fs::path p = dir / f.path;
    std::error_code ec;
    const auto size = fs::file_size(p, ec);
    std::string why;
    if (ec)
      why = "missing";
    else if (size != f.bytes)
      why = "corrupted (" + std::to_string(size) + " bytes, the manifest says " +
            std::to_string(f.bytes) + ")";
    else {
      try {
        if (sha256_file(p) != f.sha256) why = "corrupted (SHA-256 differs from the manifest)";
      } catch (const std::exception&) {
        why = "unreadable";
      }
    }
    if (why.empty()) continue;
    ok = false;
    if (problems) problems->push_back(p.string() + ": " + why);
  }
  return ok;
}

std::size_t described_samples(const fs::path& dir) {
  const fs::path file = dir / dataset_layout::kDescription;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": missing (not a kinsim dataset folder?)");
  try {
    return json_count(nlohmann::json::parse(in).at("num_samples"), "num_samples");
  } catch (const std::exception&) {
    throw std::runtime_error(file.string() + ": malformed (no num_samples)");
  }
}

namespace {

nlohmann::json read_description(const fs::path& dir) {
  const fs::path file = dir / dataset_layout::kDescription;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": missing (not a kinsim dataset folder?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    throw std::runtime_error(file.string() + ": malformed (not JSON)");
  }
}

/// layout_files.json as a record of files to check.
ManifestRecord layout_files_record(const fs::path& dir) {
  const fs::path file = dir / dataset_layout::kLayoutFiles;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": missing");
  ManifestRecord r;
  try {
    const nlohmann::json index = nlohmann::json::parse(in);
    for (const auto& f : index.at("files")) {
      const std::string path = f.at("path").get<std::string>();
      if (!path_inside_folder(path)) throw std::runtime_error("a path outside the dataset folder");
      r.files.push_back(
          {path, f.at("sha256").get<std::string>(), json_count(f.at("bytes"), "bytes")});
    }
  } catch (const std::exception&) {
    throw std::runtime_error(file.string() + ": malformed");
  }
  return r;
}

}  // namespace

std::string described_layout(const fs::path& dir) {
  const nlohmann::json d = read_description(dir);
  const auto it = d.find("layout");
  if (it == d.end()) return dataset_layout::kKinsimLayout;
  if (!it->is_string())
    throw std::runtime_error((dir / dataset_layout::kDescription).string() + ": malformed layout");
  return it->get<std::string>();
}

void finish_layout(const fs::path& dir) {
  if (described_layout(dir) == dataset_layout::kBopLayout) bop::write_scene_files(dir);
}

std::size_t merge_manifest_parts(const fs::path& dir) {
  const std::size_t total = described_samples(dir);
  const fs::path parts_dir = dir / dataset_layout::kParts;
  const std::regex name("shard-([0-9]{4})-of-([0-9]{4})\\.jsonl");
  std::map<int, fs::path> parts;
  int num_shards = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parts_dir, ec)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (!std::regex_match(file, m, name)) continue;
    const int n = std::stoi(m[2].str());
    if (num_shards && n != num_shards)
      throw std::runtime_error(parts_dir.string() + ": parts of " + std::to_string(num_shards) +
                               " and of " + std::to_string(n) + " shards; remove the stale ones");
    num_shards = n;
    parts[std::stoi(m[1].str())] = entry.path();
  }
  if (parts.empty()) {
    if (fs::exists(dir / dataset_layout::kManifest)) return total;  // already merged
    throw std::runtime_error(parts_dir.string() + ": no shard manifests to merge");
  }
  for (int i = 0; i < num_shards; ++i)
    if (!parts.count(i))
      throw std::runtime_error((parts_dir / dataset_layout::shard_file(i, num_shards)).string() +
                               ": missing (shard " + std::to_string(i) + " has not finished)");
  std::string joined;
  std::size_t expect = 0;
  for (const auto& [shard, file] : parts) {
    std::vector<std::string> malformed;
    const auto records = read_manifest(file, &malformed);
    if (!malformed.empty()) throw std::runtime_error(malformed.front());
    for (const ManifestRecord& r : records) {
      if (r.index != expect)
        throw std::runtime_error(file.string() + ": sample " + std::to_string(r.index) +
                                 " where sample " + std::to_string(expect) + " belongs");
      joined += r.line + "\n";
      ++expect;
    }
  }
  if (expect != total)
    throw std::runtime_error(parts_dir.string() + ": the parts list " + std::to_string(expect) +
                             " of " + std::to_string(total) + " samples");
  write_file_atomic(dir / dataset_layout::kManifest, joined);
  fs::remove_all(parts_dir);
  finish_layout(dir);
  return total;
}

VerifyReport verify_dataset(const fs::path& dir, int threads) {
  VerifyReport report;
  const std::size_t total = described_samples(dir);
  const fs::path manifest = dir / dataset_layout::kManifest;
  if (!fs::exists(manifest)) {
    const bool parts = fs::exists(dir / dataset_layout::kParts);
    throw std::runtime_error(manifest.string() + ": missing" +
                             (parts ? " (shard parts present: run kinsim dataset --merge first)"
                                    : " (generation has not finished)"));
  }
  const auto records = read_manifest(manifest, &report.problems);
  report.samples = records.size();
  std::vector<std::vector<std::string>> found(records.size());
  parallel_for(records.size(), threads,
               [&](std::size_t i) { check_record_files(dir, records[i], &found[i]); });
  std::vector<std::uint8_t> seen(total, 0);
  for (std::size_t i = 0; i < records.size(); ++i) {
    report.files += records[i].files.size();
    for (auto& p : found[i]) report.problems.push_back(std::move(p));
    if (records[i].index < total) seen[records[i].index] = 1;
  }
  if (described_layout(dir) == dataset_layout::kBopLayout) {
    try {
      const ManifestRecord layout_files = layout_files_record(dir);
      report.files += layout_files.files.size();
      check_record_files(dir, layout_files, &report.problems);
    } catch (const std::runtime_error& e) {
      report.problems.push_back(e.what());
    }
  }
  const auto listed = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 1));
  if (listed != total)
    report.problems.push_back(manifest.string() + ": lists " + std::to_string(listed) + " of the " +
                              std::to_string(total) + " samples in dataset.json");
  return report;
}

}  // namespace kinsim
