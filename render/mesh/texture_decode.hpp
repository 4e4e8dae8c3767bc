#pragma once
/// Image data to Textures: PNG through libpng and JPEG through libjpeg, told apart by their
/// signatures rather than file names (embedded images have none), and pixels that another
/// library (tinygltf) has already decoded.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "render/mesh/triangle_mesh.hpp"

namespace kinsim {

/// Decodes a PNG or JPEG image held in memory. Returns nullptr and sets *err for other
/// formats and corrupt data; the caller decides whether that costs more than the texture.
std::shared_ptr<Texture> decode_texture(const unsigned char* data, std::size_t size,
                                        std::string* err);

/// Reads and decodes a PNG or JPEG file (nullptr and *err as for decode_texture).
std::shared_ptr<Texture> load_texture(const std::filesystem::path& file, std::string* err);

/// `size` bytes of interleaved, row-major pixels with row 0 at the top: `channels` 1 (grey),
/// 2 (grey, alpha), 3 (RGB) or 4 (RGBA) samples of `bits` 8 or 16 (native byte order). Alpha
/// is dropped, not composited, so the stored colour survives; 16-bit samples keep their high
/// byte. nullptr and *err when the description does not fit the data.
std::shared_ptr<Texture> texture_from_pixels(const unsigned char* data, std::size_t size, int width,
                                             int height, int channels, int bits, std::string* err);

}  // namespace kinsim
