#pragma once
/// OpenEXR depth maps: one FLOAT channel "Z" (the name depth compositors expect), metres,
/// NaN where there is no return. Writes are atomic.

#include <filesystem>
#include <vector>

namespace kinsim {

void write_exr_depth(const std::filesystem::path& file, int width, int height,
                     const float* depth);

struct ExrDepth {
  int width = 0, height = 0;
  std::vector<float> depth;
};
/// Throws std::runtime_error naming the file on failure.
ExrDepth read_exr_depth(const std::filesystem::path& file);

}  // namespace kinsim
