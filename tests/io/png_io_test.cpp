#include "render/io/png_io.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/scratch_dir.hpp"
#include <unistd.h>
#include <zlib.h>

namespace kinsim {
namespace {

namespace fs = std::filesystem;

class PngTest : public testing::ScratchDirTest {};

using testing::slurp;

std::uint32_t be32(const std::string& s, std::size_t at) {
  return (std::uint32_t{static_cast<std::uint8_t>(s[at])} << 24) |
         (std::uint32_t{static_cast<std::uint8_t>(s[at + 1])} << 16) |
         (std::uint32_t{static_cast<std::uint8_t>(s[at + 2])} << 8) |
         std::uint32_t{static_cast<std::uint8_t>(s[at + 3])};
}

/// Unfiltered scanlines of a non-interlaced PNG, decoded without libpng (zlib only), to check
/// the byte order on disk independently of our reader. Handles filter types None and Up.
std::vector<std::uint8_t> raw_rows(const std::string& png, std::size_t row_bytes,
                                   std::size_t rows) {
  std::string idat;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t length = be32(png, at);
    if (png.compare(at + 4, 4, "IDAT") == 0) idat += png.substr(at + 8, length);
    at += 12 + length;
  }
  std::vector<std::uint8_t> inflated((row_bytes + 1) * rows);
  uLongf size = static_cast<uLongf>(inflated.size());
  EXPECT_EQ(uncompress(inflated.data(), &size, reinterpret_cast<const Bytef*>(idat.data()),
                       static_cast<uLong>(idat.size())),
            Z_OK);
  std::vector<std::uint8_t> out(row_bytes * rows, 0);
  for (std::size_t y = 0; y < rows; ++y) {
    const std::uint8_t filter = inflated[y * (row_bytes + 1)];
    EXPECT_TRUE(filter == 0 || filter == 2) << "filter " << int{filter};
    for (std::size_t x = 0; x < row_bytes; ++x) {
      std::uint8_t v = inflated[y * (row_bytes + 1) + 1 + x];
      if (filter == 2 && y > 0) v = static_cast<std::uint8_t>(v + out[(y - 1) * row_bytes + x]);
      out[y * row_bytes + x] = v;
    }
  }
  return out;
}

TEST_F(PngTest, Gray16RoundTrip) {
  const int w = 7, h = 5;
  std::vector<std::uint16_t> values(w * h);
  for (int i = 0; i < w * h; ++i) values[i] = static_cast<std::uint16_t>(i * 1543 + 17);
  values[0] = 0;
  values[1] = 65535;
  values[2] = 0x0102;
  const fs::path file = dir_ / "depth.png";
  write_png_gray16(file, w, h, values.data());
  const PngImage img = read_png(file);
  EXPECT_EQ(img.width, w);
  EXPECT_EQ(img.height, h);
  EXPECT_EQ(img.channels, 1);
  EXPECT_EQ(img.bit_depth, 16);
  EXPECT_EQ(img.samples, values);
}

TEST_F(PngTest, Gray16IsBigEndianOnDisk) {
  const std::uint16_t values[4] = {0x0102, 0xA0B0, 0x0003, 0xFF00};
  const fs::path file = dir_ / "order.png";
  write_png_gray16(file, 2, 2, values);
  const std::string png = slurp(file);
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.compare(12, 4, "IHDR"), 0);
  EXPECT_EQ(be32(png, 16), 2u);              // width
  EXPECT_EQ(be32(png, 20), 2u);              // height
  EXPECT_EQ(static_cast<int>(png[24]), 16);  // bit depth
  EXPECT_EQ(static_cast<int>(png[25]), 0);   // grey
  const std::vector<std::uint8_t> expected = {0x01, 0x02, 0xA0, 0xB0, 0x00, 0x03, 0xFF, 0x00};
  EXPECT_EQ(raw_rows(png, 4, 2), expected);
}

TEST_F(PngTest, Rgb8RoundTrip) {
  const int w = 13, h = 4;
  std::vector<std::uint8_t> rgb(w * h * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 37 + 5);
  const fs::path file = dir_ / "sub" / "colour.png";
  write_png_rgb8(file, w, h, rgb.data());
  const PngImage img = read_png(file);
  EXPECT_EQ(img.width, w);
  EXPECT_EQ(img.height, h);
  EXPECT_EQ(img.channels, 3);
  EXPECT_EQ(img.bit_depth, 8);
  ASSERT_EQ(img.samples.size(), rgb.size());
  for (std::size_t i = 0; i < rgb.size(); ++i) ASSERT_EQ(img.samples[i], rgb[i]) << i;
  EXPECT_EQ(raw_rows(slurp(file), w * 3, h), rgb);
}

TEST_F(PngTest, VgaDepthStaysSmall) {
  // A smooth ramp with holes, like a depth map: fast compression must still compress.
  const int w = 640, h = 480;
  std::vector<std::uint16_t> mm(w * h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      mm[v * w + u] = (u / 40 + v / 40) % 5 == 0 ? 0 : static_cast<std::uint16_t>(800 + u + 2 * v);
  const fs::path file = dir_ / "vga.png";
  write_png_gray16(file, w, h, mm.data());
  EXPECT_LT(fs::file_size(file), static_cast<std::uintmax_t>(w * h * 2 / 3));
  EXPECT_EQ(read_png(file).samples, mm);
}

TEST_F(PngTest, ReadErrorsNameTheFile) {
  const fs::path missing = dir_ / "missing.png";
  try {
    read_png(missing);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing.string() + ": ", 0), 0u) << e.what();
  }

  const fs::path text = dir_ / "text.png";
  std::ofstream(text) << "this is not a picture";
  try {
    read_png(text);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), text.string() + ": not a PNG file");
  }

  // A valid signature and header, then nothing: libpng's own error path.
  const std::uint8_t rgb[12] = {};
  const fs::path good = dir_ / "good.png";
  write_png_rgb8(good, 2, 2, rgb);
  const std::string bytes = slurp(good);
  const fs::path cut = dir_ / "cut.png";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, 40);
  try {
    read_png(cut);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(cut.string() + ": ", 0), 0u) << e.what();
  }
}

TEST_F(PngTest, WriteRejectsBadSize) {
  const std::uint8_t rgb[3] = {};
  EXPECT_THROW(write_png_rgb8(dir_ / "zero.png", 0, 1, rgb), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir_ / "zero.png"));
}

}  // namespace
}  // namespace kinsim
