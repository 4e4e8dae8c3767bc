#pragma once
/// Renders a dataset plan (or one shard of it) into a folder, resumably: samples already on
/// disk whose files match their recorded SHA-256 are kept, everything else is rendered, and the
/// folder ends byte-identical to one written by a single uninterrupted run.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "dataset/dataset_plan.hpp"
#include "dataset/dataset_spec.hpp"

namespace kinsim {

struct DatasetRunOptions {
  std::filesystem::path out;
  int shard = 0;
  int num_shards = 1;
  bool sharded = false;  ///< write manifest.parts/ for a later merge, not manifest.jsonl
  int threads = 0;       ///< 0: all hardware threads; files do not depend on it
  /// "kinsim" (PCD samples) or "bop" (the BOP layout, dataset/bop_layout.hpp)
  std::string layout = "kinsim";
};

struct DatasetRunResult {
  std::size_t samples = 0;   ///< in this shard
  std::size_t rendered = 0;  ///< rendered now
  std::size_t kept = 0;      ///< found on disk, checksums matching
};

/// dataset.json's text: the same for every shard and every run of the same spec, version and
/// layout. The kinsim layout's names no layout.
std::string dataset_description(const DatasetSpec& spec, const DatasetPlan& plan,
                                const std::string& layout = "kinsim");

/// Runs the shard. Throws std::runtime_error (one line) when the folder cannot be written or
/// holds another dataset; what was written before stays valid. `progress(done, total)` is
/// called from the worker threads, one call at a time.
DatasetRunResult generate_dataset(
    const DatasetSpec& spec, const DatasetPlan& plan, const DatasetRunOptions& options,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace kinsim
