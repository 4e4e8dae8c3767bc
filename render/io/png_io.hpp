#pragma once
/// PNG through libpng: 8-bit RGB pictures, 8-bit masks and 16-bit single-channel images (depth
/// in mm, ids). All writes are atomic; the *_bytes functions return a file's bytes for callers
/// that hash what they write.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace kinsim {

void write_png_rgb8(const std::filesystem::path& file, int width, int height,
                    const std::uint8_t* rgb);
void write_png_gray16(const std::filesystem::path& file, int width, int height,
                      const std::uint16_t* values);

/// The bytes of the PNG file write_png_rgb8 / an 8-bit gray one / write_png_gray16 would write.
std::string png_rgb8_bytes(int width, int height, const std::uint8_t* rgb);
std::string png_gray8_bytes(int width, int height, const std::uint8_t* values);
std::string png_gray16_bytes(int width, int height, const std::uint16_t* values);

/// A decoded PNG: samples widened to 16 bits, `channels` per pixel, row-major.
struct PngImage {
  int width = 0, height = 0, channels = 0, bit_depth = 0;
  std::vector<std::uint16_t> samples;
};
/// Throws std::runtime_error naming the file when it is missing or not a PNG.
PngImage read_png(const std::filesystem::path& file);

}  // namespace kinsim
