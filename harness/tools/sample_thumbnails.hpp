#pragma once
/// Small pictures of a dataset sample for the browser page: its depth through the colour map,
/// its labels in distinct colours and its RGB, each about 160 px wide; of a BOP-layout sample,
/// its depth image through the colour map beside its own mask and RGB images.

#include <filesystem>
#include <string>
#include <vector>

#include "render/sensor/sensor_model.hpp"

namespace kinsim::harness {

struct Thumbnail {
  std::string what;  ///< "depth", "labels" or "rgb"
  std::string path;  ///< relative to the dataset folder
};

/// Reads the organized frame `frame_pcd` (a path relative to `root`, as the manifest lists it)
/// and writes root/browse/<its path without .pcd>.{depth,labels,rgb}.png; depth is coloured
/// over `sensor`'s range. Throws std::runtime_error naming the file when it cannot be read.
std::vector<Thumbnail> write_sample_thumbnails(const std::filesystem::path& root,
                                               const std::string& frame_pcd,
                                               const SensorModel& sensor);

/// A BOP-layout sample's images, paths relative to the dataset folder ("" when not listed).
struct BopSampleFiles {
  std::string depth, mask_visib, rgb;
};

/// Writes root/browse/<depth path without .png>.depth.png, the 16-bit depth image (value x
/// `depth_scale_mm` mm, 0 = no return) coloured over `sensor`'s range; returns it with the
/// sample's mask_visib and rgb files as they are. Throws naming the file it cannot read.
std::vector<Thumbnail> write_bop_thumbnails(const std::filesystem::path& root,
                                            const BopSampleFiles& files, double depth_scale_mm,
                                            const SensorModel& sensor);

}  // namespace kinsim::harness
