#include "render/io/png_io.hpp"

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <png.h>

#include "common/atomic_file.hpp"

namespace kinsim {

namespace {

// libpng reports errors by longjmp. The functions that call setjmp keep every piece of state
// in caller-owned structs, so nothing with a destructor is skipped and no local is clobbered.

struct PngError {
  char message[256] = "unknown libpng error";
};

void on_error(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->message, sizeof(error->message), "%s", message);
  png_longjmp(png, 1);
}

/// Warnings (e.g. odd ancillary chunks) do not affect the pixels; stay quiet.
void on_warning(png_structp, png_const_charp) {}

constexpr bool kLittleEndian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

struct MemorySink {
  std::string bytes;
  bool failed = false;
};

void write_to_memory(png_structp png, png_bytep data, std::size_t size) {
  auto* sink = static_cast<MemorySink*>(png_get_io_ptr(png));
  if (sink->failed) return;
  // An exception must not cross libpng's C frames; remember and report after encoding.
  try {
    sink->bytes.append(reinterpret_cast<const char*>(data), size);
  } catch (...) {
    sink->failed = true;
  }
}

void flush_nothing(png_structp) {}

struct WriteHandles {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~WriteHandles() {
    if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
  }
};

struct EncodeJob {
  int width, height, color_type, bit_depth;
  png_bytep* rows;
  MemorySink* sink;
};

bool encode(WriteHandles* h, const EncodeJob* job) {
  if (setjmp(png_jmpbuf(h->png))) return false;
  png_set_write_fn(h->png, job->sink, write_to_memory, flush_nothing);
  png_set_IHDR(h->png, h->info, static_cast<png_uint_32>(job->width),
               static_cast<png_uint_32>(job->height), job->bit_depth, job->color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Thousands of frames per run: the fastest zlib level; the UP filter alone costs little and
  // still shrinks smooth depth maps well (adaptive filter selection would try all five).
  png_set_compression_level(h->png, 1);
  png_set_filter(h->png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_write_info(h->png, h->info);
  if (job->bit_depth == 16 && kLittleEndian) png_set_swap(h->png);  // PNG is big-endian
  png_write_image(h->png, job->rows);
  png_write_end(h->png, nullptr);
  return true;
}

/// The PNG file's bytes; `what` names the image in messages.
std::string encode_png(const std::string& what, int width, int height, int color_type,
                       int bit_depth, int channels, const void* pixels) {
  if (width <= 0 || height <= 0)
    throw std::runtime_error(what + ": invalid image size " + std::to_string(width) + "x" +
                             std::to_string(height));
  if (!pixels) throw std::runtime_error(what + ": no pixel data");

  const std::size_t row_bytes =
      static_cast<std::size_t>(width) * static_cast<std::size_t>(channels * bit_depth / 8);
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  auto* base = static_cast<png_bytep>(const_cast<void*>(pixels));  // libpng only reads rows
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = base + y * row_bytes;

  MemorySink sink;
  sink.bytes.reserve(row_bytes * rows.size() / 2 + 1024);
  PngError error;
  WriteHandles h;
  h.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  if (h.png) h.info = png_create_info_struct(h.png);
  if (!h.png || !h.info) throw std::runtime_error(what + ": out of memory");

  const EncodeJob job{width, height, color_type, bit_depth, rows.data(), &sink};
  if (!encode(&h, &job)) throw std::runtime_error(what + ": " + error.message);
  if (sink.failed) throw std::runtime_error(what + ": out of memory");
  return std::move(sink.bytes);
}

void write_png(const std::filesystem::path& file, int width, int height, int color_type,
               int bit_depth, int channels, const void* pixels) {
  write_file_atomic(
      file, encode_png(file.string(), width, height, color_type, bit_depth, channels, pixels));
}

struct MemorySource {
  const png_byte* data;
  std::size_t size;
  std::size_t pos;
};

void read_from_memory(png_structp png, png_bytep out, std::size_t size) {
  auto* src = static_cast<MemorySource*>(png_get_io_ptr(png));
  if (src->size - src->pos < size) png_error(png, "file is truncated");
  std::memcpy(out, src->data + src->pos, size);
  src->pos += size;
}

struct ReadHandles {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadHandles() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  }
};

struct DecodeJob {
  MemorySource* source;
  PngImage* image;
  std::vector<png_byte>* raw;
  std::vector<png_bytep>* rows;
};

bool decode(ReadHandles* h, DecodeJob* job) {
  if (setjmp(png_jmpbuf(h->png))) return false;
  png_set_read_fn(h->png, job->source, read_from_memory);
  png_read_info(h->png, h->info);
  const int color_type = png_get_color_type(h->png, h->info);
  const int depth = png_get_bit_depth(h->png, h->info);
  // Normalise to 8- or 16-bit gray, gray+alpha, RGB or RGBA.
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(h->png);
  if (color_type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(h->png);
  if (png_get_valid(h->png, h->info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(h->png);
  if (depth == 16 && kLittleEndian) png_set_swap(h->png);
  png_set_interlace_handling(h->png);
  png_read_update_info(h->png, h->info);

  PngImage& image = *job->image;
  image.width = static_cast<int>(png_get_image_width(h->png, h->info));
  image.height = static_cast<int>(png_get_image_height(h->png, h->info));
  image.channels = png_get_channels(h->png, h->info);
  image.bit_depth = png_get_bit_depth(h->png, h->info);
  const std::size_t row_bytes = png_get_rowbytes(h->png, h->info);
  job->raw->resize(row_bytes * static_cast<std::size_t>(image.height));
  job->rows->resize(static_cast<std::size_t>(image.height));
  for (std::size_t y = 0; y < job->rows->size(); ++y)
    (*job->rows)[y] = job->raw->data() + y * row_bytes;
  png_read_image(h->png, job->rows->data());
  png_read_end(h->png, nullptr);
  return true;
}

}  // namespace

void write_png_rgb8(const std::filesystem::path& file, int width, int height,
                    const std::uint8_t* rgb) {
  write_png(file, width, height, PNG_COLOR_TYPE_RGB, 8, 3, rgb);
}

void write_png_gray16(const std::filesystem::path& file, int width, int height,
                      const std::uint16_t* values) {
  write_png(file, width, height, PNG_COLOR_TYPE_GRAY, 16, 1, values);
}

std::string png_rgb8_bytes(int width, int height, const std::uint8_t* rgb) {
  return encode_png("RGB image", width, height, PNG_COLOR_TYPE_RGB, 8, 3, rgb);
}

std::string png_gray8_bytes(int width, int height, const std::uint8_t* values) {
  return encode_png("8-bit image", width, height, PNG_COLOR_TYPE_GRAY, 8, 1, values);
}

std::string png_gray16_bytes(int width, int height, const std::uint16_t* values) {
  return encode_png("16-bit image", width, height, PNG_COLOR_TYPE_GRAY, 16, 1, values);
}

PngImage read_png(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open: " + std::strerror(errno));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(file.string() + ": read failed");
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw std::runtime_error(file.string() + ": not a PNG file");

  PngError error;
  ReadHandles h;
  h.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  if (h.png) h.info = png_create_info_struct(h.png);
  if (!h.png || !h.info) throw std::runtime_error(file.string() + ": out of memory");

  MemorySource source{reinterpret_cast<const png_byte*>(bytes.data()), bytes.size(), 0};
  PngImage image;
  std::vector<png_byte> raw;
  std::vector<png_bytep> rows;
  DecodeJob job{&source, &image, &raw, &rows};
  if (!decode(&h, &job)) throw std::runtime_error(file.string() + ": " + error.message);

  const std::size_t count = static_cast<std::size_t>(image.width) *
                            static_cast<std::size_t>(image.height) *
                            static_cast<std::size_t>(image.channels);
  image.samples.resize(count);
  if (image.bit_depth == 16) {
    std::memcpy(image.samples.data(), raw.data(), count * sizeof(std::uint16_t));
  } else {
    for (std::size_t i = 0; i < count; ++i) image.samples[i] = raw[i];
  }
  return image;
}

}  // namespace kinsim
