#include "render/io/exr_io.hpp"

#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>

#include "common/atomic_file.hpp"

namespace kinsim {

namespace {

/// The whole file is built in memory and lands with one write, like the other writers.
class MemoryOStream : public Imf::OStream {
 public:
  MemoryOStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    const std::size_t end = pos_ + static_cast<std::size_t>(n);
    if (end > bytes_.size()) bytes_.resize(end);
    std::memcpy(&bytes_[pos_], c, static_cast<std::size_t>(n));
    pos_ = end;
  }
  uint64_t tellp() override { return pos_; }
  void seekp(uint64_t pos) override { pos_ = static_cast<std::size_t>(pos); }
  const std::string& bytes() const { return bytes_; }
  void reserve(std::size_t n) { bytes_.reserve(n); }

 private:
  std::string bytes_;
  std::size_t pos_ = 0;
};

/// Lossless. On a noisy VGA depth map with holes PIZ wrote in ~11 ms to 0.57 MB, where ZIPS
/// took ~36 ms for 1.07 MB and no compression ~5 ms for 1.24 MB.
constexpr Imf::Compression kCompression = Imf::PIZ_COMPRESSION;

}  // namespace

void write_exr_depth(const std::filesystem::path& file, int width, int height, const float* depth) {
  if (width <= 0 || height <= 0)
    throw std::runtime_error(file.string() + ": invalid image size " + std::to_string(width) + "x" +
                             std::to_string(height));
  if (!depth) throw std::runtime_error(file.string() + ": no depth data");
  MemoryOStream stream;
  try {
    Imf::Header header(width, height);
    header.compression() = kCompression;
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    stream.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4 + 4096);
    Imf::OutputFile out(stream, header);
    Imf::FrameBuffer frame_buffer;
    // OpenEXR's Slice wants a mutable base pointer but only reads through it when writing.
    frame_buffer.insert("Z",
                        Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(depth)),
                                   sizeof(float), sizeof(float) * static_cast<std::size_t>(width)));
    out.setFrameBuffer(frame_buffer);
    out.writePixels(height);
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  write_file_atomic(file, stream.bytes());
}

ExrDepth read_exr_depth(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw std::runtime_error(file.string() + ": no such file");
  ExrDepth result;
  try {
    Imf::InputFile in(file.c_str());
    const Imath::Box2i window = in.header().dataWindow();
    if (!in.header().channels().findChannel("Z")) throw std::runtime_error("no \"Z\" channel");
    result.width = window.max.x - window.min.x + 1;
    result.height = window.max.y - window.min.y + 1;
    result.depth.assign(
        static_cast<std::size_t>(result.width) * static_cast<std::size_t>(result.height),
        std::numeric_limits<float>::quiet_NaN());
    const std::ptrdiff_t x_stride = sizeof(float);
    const std::ptrdiff_t y_stride = x_stride * result.width;
    // OpenEXR addresses pixel (x, y) as base + x * xStride + y * yStride in data-window
    // coordinates, so the base is shifted back by the window origin.
    char* base = reinterpret_cast<char*>(result.depth.data()) - window.min.x * x_stride -
                 window.min.y * y_stride;
    Imf::FrameBuffer frame_buffer;
    frame_buffer.insert("Z", Imf::Slice(Imf::FLOAT, base, static_cast<std::size_t>(x_stride),
                                        static_cast<std::size_t>(y_stride), 1, 1,
                                        std::numeric_limits<float>::quiet_NaN()));
    in.setFrameBuffer(frame_buffer);
    in.readPixels(window.min.y, window.max.y);
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  return result;
}

}  // namespace kinsim
