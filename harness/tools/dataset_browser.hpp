#pragma once
/// kinsim dataset --browse DIR: DIR/index.html, one static page to look through a dataset
/// (thumbnails of each sample's depth, labels and RGB under DIR/browse/, filters by class,
/// split and sensor, the manifest's entry of a sample on click; DIR/index.html#KEY opens with
/// that sample shown), opened from file:// with no
/// server and no network.

#include <cstddef>
#include <filesystem>

namespace kinsim::harness {

struct BrowseResult {
  std::size_t samples = 0;
  std::size_t without_pictures = 0;  ///< samples whose frame could not be read (warned about)
};

/// Either layout: kinsim's (thumbnails made from each frame's PCD) or BOP's (the depth image
/// coloured; the mask and RGB images shown as they are). Throws UsageError (one line) when
/// `dir` is not a kinsim dataset or has no manifest.jsonl yet (a sharded run before --merge).
BrowseResult write_dataset_browser(const std::filesystem::path& dir, int threads);

}  // namespace kinsim::harness
