#pragma once
/// A small reader for the x, y, z fields of PCD v0.7 files (ascii, binary and
/// binary_compressed), enough to measure real Kinect frames without linking PCL.

#include <filesystem>
#include <vector>

namespace kinsim::cli {

/// An organized (or unorganized: height 1) cloud's coordinates; NaN where PCL stores NaN.
struct PcdXyz {
  int width = 0, height = 0;
  std::vector<float> x, y, z;
};

/// Throws std::runtime_error naming the file for anything it cannot read.
PcdXyz read_pcd_xyz(const std::filesystem::path& file);

}  // namespace kinsim::cli
