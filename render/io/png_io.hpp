#pragma once
/// PNG through libpng: 8-bit RGB pictures and 16-bit single-channel images (depth in mm, ids).
/// All writes are atomic.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace kinsim {

void write_png_rgb8(const std::filesystem::path& file, int width, int height,
                    const std::uint8_t* rgb);
void write_png_gray16(const std::filesystem::path& file, int width, int height,
                      const std::uint16_t* values);

/// A decoded PNG: samples widened to 16 bits, `channels` per pixel, row-major.
struct PngImage {
  int width = 0, height = 0, channels = 0, bit_depth = 0;
  std::vector<std::uint16_t> samples;
};
/// Throws std::runtime_error naming the file when it is missing or not a PNG.
PngImage read_png(const std::filesystem::path& file);

}  // namespace kinsim
