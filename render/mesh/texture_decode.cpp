#include "render/mesh/texture_decode.hpp"

#include <algorithm>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include <jpeglib.h>
#include <png.h>

namespace kinsim {
namespace {

/// Larger images are corrupt headers or not worth the memory: a Kinect-range texture never
/// needs 256 megapixels.
constexpr std::size_t kMaxPixels = std::size_t{1} << 28;

bool size_ok(std::size_t width, std::size_t height, std::string* err) {
  if (width == 0 || height == 0 || width > kMaxPixels / height) {
    *err = "image size " + std::to_string(width) + " x " + std::to_string(height) + " unusable";
    return false;
  }
  return true;
}

std::shared_ptr<Texture> decode_png(const unsigned char* data, std::size_t size, std::string* err) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, data, size)) {
    *err = image.message;
    return nullptr;
  }
  if (!size_ok(image.width, image.height, err)) {
    png_image_free(&image);
    return nullptr;
  }
  // RGBA then dropping alpha keeps the stored colour; reading RGB would composite onto black.
  image.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, rgba.data(), 0, nullptr)) {
    *err = image.message;
    png_image_free(&image);
    return nullptr;
  }
  std::string unused;
  return texture_from_pixels(rgba.data(), rgba.size(), static_cast<int>(image.width),
                             static_cast<int>(image.height), 4, 8, &unused);
}

/// libjpeg reports fatal errors through a callback that must not return.
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpeg_quiet(j_common_ptr) {}  // recoverable warnings: the texture is still usable

void jpeg_fail(j_common_ptr info) {
  auto* e = reinterpret_cast<JpegError*>(info->err);
  info->err->format_message(info, e->message);
  std::longjmp(e->jump, 1);
}

/// Decodes into `tex`; false with the cause in `err`. The caller owns every object with a
/// destructor, so libjpeg's longjmp skips none and nothing here is clobbered.
bool decode_jpeg_into(const unsigned char* data, std::size_t size, Texture& tex, std::string& err) {
  jpeg_decompress_struct info{};
  JpegError jerr{};
  info.err = jpeg_std_error(&jerr.mgr);
  jerr.mgr.error_exit = jpeg_fail;
  jerr.mgr.output_message = jpeg_quiet;
  if (setjmp(jerr.jump)) {
    err = jerr.message;
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, data, static_cast<unsigned long>(size));
  jpeg_read_header(&info, TRUE);
  info.out_color_space = JCS_RGB;
  jpeg_start_decompress(&info);
  if (!size_ok(info.output_width, info.output_height, &err)) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  tex.width = static_cast<int>(info.output_width);
  tex.height = static_cast<int>(info.output_height);
  tex.rgb.resize(static_cast<std::size_t>(tex.width) * tex.height * 3);
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = &tex.rgb[static_cast<std::size_t>(info.output_scanline) * tex.width * 3];
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

std::shared_ptr<Texture> decode_jpeg(const unsigned char* data, std::size_t size,
                                     std::string* err) {
  auto tex = std::make_shared<Texture>();
  return decode_jpeg_into(data, size, *tex, *err) ? tex : nullptr;
}

}  // namespace

std::shared_ptr<Texture> decode_texture(const unsigned char* data, std::size_t size,
                                        std::string* err) {
  static const unsigned char kPng[] = {0x89, 'P', 'N', 'G'};
  if (size >= 4 && std::equal(kPng, kPng + 4, data)) return decode_png(data, size, err);
  if (size >= 2 && data[0] == 0xFF && data[1] == 0xD8) return decode_jpeg(data, size, err);
  *err = "unsupported image format (PNG or JPEG expected)";
  return nullptr;
}

std::shared_ptr<Texture> load_texture(const std::filesystem::path& file, std::string* err) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    *err = "cannot be read";
    return nullptr;
  }
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  return decode_texture(bytes.data(), bytes.size(), err);
}

std::shared_ptr<Texture> texture_from_pixels(const unsigned char* data, std::size_t size, int width,
                                             int height, int channels, int bits, std::string* err) {
  if (channels < 1 || channels > 4 || (bits != 8 && bits != 16)) {
    *err = std::to_string(channels) + " channels of " + std::to_string(bits) + " bits unsupported";
    return nullptr;
  }
  if (width < 0 || height < 0 ||
      !size_ok(static_cast<std::size_t>(width), static_cast<std::size_t>(height), err)) {
    return nullptr;
  }
  const std::size_t n = static_cast<std::size_t>(width) * height;
  const std::size_t sample_bytes = bits / 8;
  if (size < n * channels * sample_bytes) {
    *err = "pixel data shorter than " + std::to_string(width) + " x " + std::to_string(height);
    return nullptr;
  }
  auto sample = [&](std::size_t i) -> std::uint8_t {
    if (sample_bytes == 1) return data[i];
    std::uint16_t v;
    std::memcpy(&v, data + 2 * i, 2);
    return static_cast<std::uint8_t>(v >> 8);
  };
  auto tex = std::make_shared<Texture>();
  tex->width = width;
  tex->height = height;
  tex->rgb.resize(n * 3);
  // Grey (with or without alpha) fills all three colour channels.
  const bool grey = channels < 3;
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t c = 0; c < 3; ++c) {
      tex->rgb[3 * p + c] = sample(p * channels + (grey ? 0 : c));
    }
  }
  return tex;
}

}  // namespace kinsim
