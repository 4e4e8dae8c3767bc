#pragma once
/// kinsim dataset --browse DIR: DIR/index.html, one static page to look through a dataset
/// (thumbnails of each sample's depth, labels and RGB under DIR/browse/, filters by class,
/// split and sensor, the manifest's entry of a sample on click), opened from file:// with no
/// server and no network.

#include <cstddef>
#include <filesystem>

namespace kinsim::harness {

struct BrowseResult {
  std::size_t samples = 0;
  std::size_t without_pictures = 0;  ///< samples whose frame could not be read (warned about)
};

/// Throws UsageError (one line) when `dir` is not a kinsim dataset, has no manifest.jsonl yet
/// (a sharded run before --merge) or is in the BOP layout.
BrowseResult write_dataset_browser(const std::filesystem::path& dir, int threads);

}  // namespace kinsim::harness
