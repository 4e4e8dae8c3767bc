#pragma once
/// A dataset folder's index files and the checks on them.
///
///   dataset.json              the set: spec hash, seed, sensors, views, classes, instances,
///                             labels, conventions; the same bytes from every shard and run
///   manifest.jsonl            one JSON line per sample, in sample order, each listing its files
///                             with their SHA-256 and size
///   manifest.parts/shard-I-of-N.jsonl   a shard's lines, until `kinsim dataset --merge` joins
///                             them into manifest.jsonl
///   .journal/shard-I-of-N.jsonl         lines appended as samples finish, so an interrupted
///                             run resumes; removed when its run completes
///   samples/<instance>/<sensor>/<view>.pcd, <view>.object.pcd     the sample files
///   layout_files.json         the BOP layout only (dataset/bop_layout.hpp): the files made
///                             from the whole manifest (scene JSON files, models_info.json,
///                             camera files) with their SHA-256 and size

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace kinsim {

namespace dataset_layout {
inline constexpr const char* kDescription = "dataset.json";
inline constexpr const char* kManifest = "manifest.jsonl";
inline constexpr const char* kParts = "manifest.parts";
inline constexpr const char* kJournal = ".journal";
inline constexpr const char* kLayoutFiles = "layout_files.json";
inline constexpr const char* kKinsimLayout = "kinsim";
inline constexpr const char* kBopLayout = "bop";
/// "shard-0002-of-0004.jsonl"
std::string shard_file(int shard, int num_shards);
}  // namespace dataset_layout

struct ManifestFile {
  std::string path;  ///< relative to the dataset folder
  std::string sha256;
  std::uintmax_t bytes = 0;
};

/// One line of a manifest, parsed enough to check it; `line` is the text as written.
struct ManifestRecord {
  std::size_t index = 0;
  std::string key;
  std::vector<ManifestFile> files;
  std::string line;
};

/// The records of a JSONL file. A line that does not parse is reported in `malformed` as
/// "<file>:<line>: malformed record" (a journal's last line may be cut by a kill) and skipped.
std::vector<ManifestRecord> read_manifest(const std::filesystem::path& file,
                                          std::vector<std::string>* malformed = nullptr);
ManifestRecord parse_manifest_line(const std::string& line);  ///< throws std::runtime_error

/// Appends "<dir>/<path>: missing" or "<dir>/<path>: corrupted (...)" for every file of the
/// record that is not on disk exactly as listed; returns whether all are.
bool check_record_files(const std::filesystem::path& dir, const ManifestRecord& record,
                        std::vector<std::string>* problems = nullptr);

/// Number of samples that dataset.json promises; throws std::runtime_error naming the file.
std::size_t described_samples(const std::filesystem::path& dir);

/// The layout dataset.json names ("kinsim" when it names none, as kinsim-layout folders do).
std::string described_layout(const std::filesystem::path& dir);

/// Writes the files a layout makes from the whole manifest (the BOP scene files; nothing for
/// the kinsim layout), once manifest.jsonl lists every sample.
void finish_layout(const std::filesystem::path& dir);

/// Joins manifest.parts/shard-*-of-N.jsonl into manifest.jsonl once all N parts are there and
/// together list every sample once, in order; then removes the parts and finishes the layout.
/// Returns the sample count; throws std::runtime_error (one line) when parts are missing or
/// inconsistent.
std::size_t merge_manifest_parts(const std::filesystem::path& dir);

struct VerifyReport {
  std::size_t samples = 0, files = 0;
  std::vector<std::string> problems;  ///< one line each
};
/// Re-checks every file that manifest.jsonl lists (existence, size, SHA-256), and those of
/// layout_files.json in the BOP layout, and that the manifest lists every sample dataset.json
/// promises.
VerifyReport verify_dataset(const std::filesystem::path& dir, int threads = 0);

}  // namespace kinsim
