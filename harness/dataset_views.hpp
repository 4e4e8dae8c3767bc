#pragma once
/// A rendered dataset's object views read back as VFH views: each manifest record with its
/// object cloud (`<key>.object.pcd`, cut out by the label image) turned into one descriptor.
/// `kinsim train` and the recognition experiments share it, so a model's training views and an
/// experiment's test views are described the same way.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "recognition/global/height_profile.hpp"
#include "recognition/global/object_vfh.hpp"
#include "recognition/global/vfh_view_database.hpp"
#include "recognition/global/view_extent.hpp"

namespace kinsim::harness {

struct DatasetView {
  recognition::ViewRecord record;
  std::string split, noise;
  nlohmann::json manifest;                      ///< the sample's manifest record as written
  std::optional<core::VfhSignature> signature;  ///< none when the view is too small
  /// The view's metric size in the world's gravity frame, from the manifest's camera_pose;
  /// none when the record has no camera pose or the cloud no point.
  std::optional<recognition::ViewExtent> extent;
  /// The view's silhouette by height band in the same frame; none where extent is none.
  std::optional<recognition::HeightProfile> profile;
  /// m, the median range of the object's points from the sensor: what a query's distance is
  /// known by (0 when the cloud has no point).
  float range = 0;
  std::string skipped;  ///< why there is no signature
};

/// Every record of DIR/manifest.jsonl whose split is in `splits` (empty: all), in manifest
/// order, described with `descriptor` on `threads` threads (results do not depend on them).
/// Throws std::runtime_error naming the file for a missing manifest or an unreadable cloud.
std::vector<DatasetView> read_dataset_views(
    const std::filesystem::path& dir, const std::vector<std::string>& splits,
    const recognition::ObjectVfhOptions& descriptor, int threads,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The views that have a signature, as a database.
recognition::VfhViewDatabase view_database(const std::vector<DatasetView>& views);

}  // namespace kinsim::harness
