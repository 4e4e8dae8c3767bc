#include "render/io/preview.hpp"

#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "render/io/png_io.hpp"

namespace kinsim {
namespace {

namespace fs = std::filesystem;

Rgb8 pixel(const Picture& p, int u, int v) {
  const std::size_t i = 3 * (static_cast<std::size_t>(v) * p.width + u);
  return {p.rgb[i], p.rgb[i + 1], p.rgb[i + 2]};
}

TEST(Preview, DepthPictureColoursValidPixelsOnly) {
  const SensorModel s = SensorModel::kinect_qvga();
  std::vector<float> depth(s.pixel_count(), Frame::kInvalid);
  depth[0] = static_cast<float>(s.min_range + 0.1 * (s.max_range - s.min_range));
  depth[1] = static_cast<float>(s.max_range);
  depth[2] = 2.0f;
  depth[3] = 0.0f;
  depth[5] = static_cast<float>(s.min_range);
  depth[6] = 0.1f;  // nearer than the sensor reports: clamped to the first colour
  const Picture p = depth_picture(depth, s);
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 240);
  EXPECT_EQ(p.rgb.size(), 320u * 240u * 3u);
  EXPECT_NE(pixel(p, 0, 0), (Rgb8{0, 0, 0}));
  EXPECT_NE(pixel(p, 0, 0), pixel(p, 1, 0));
  EXPECT_NE(pixel(p, 2, 0), pixel(p, 1, 0));
  EXPECT_EQ(pixel(p, 3, 0), (Rgb8{0, 0, 0}));
  EXPECT_EQ(pixel(p, 4, 0), (Rgb8{0, 0, 0}));
  EXPECT_EQ(pixel(p, 5, 0), pixel(p, 6, 0));
  // Turbo runs from blue (near) to dark red (far).
  EXPECT_GT(pixel(p, 0, 0)[2], pixel(p, 0, 0)[0]);
  EXPECT_GT(pixel(p, 1, 0)[0], pixel(p, 1, 0)[2]);
  EXPECT_THROW(depth_picture(std::vector<float>(5), s), std::invalid_argument);
}

TEST(Preview, LabelColoursAreStableAndDistinct) {
  std::vector<std::uint16_t> ids(64);
  for (int i = 0; i < 64; ++i) ids[i] = static_cast<std::uint16_t>(i);
  const Picture a = label_picture(ids, 8, 8);
  const Picture b = label_picture(ids, 8, 8);
  EXPECT_EQ(a.width, 8);
  EXPECT_EQ(a.height, 8);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(pixel(a, 0, 0), (Rgb8{0, 0, 0}));
  std::set<Rgb8> colours;
  for (int i = 1; i < 64; ++i) {
    const Rgb8 c = pixel(a, i % 8, i / 8);
    EXPECT_GE(std::max({c[0], c[1], c[2]}), 190) << "label " << i << " too dark";
    colours.insert(c);
  }
  EXPECT_EQ(colours.size(), 63u);

  // The colour depends on the id alone, not on where or with what else it appears.
  const std::vector<std::uint16_t> one = {0, 0, 0, 17};
  EXPECT_EQ(pixel(label_picture(one, 2, 2), 1, 1), pixel(a, 1, 2));
}

TEST(Preview, MotionIsRedOverGrey) {
  Frame f;
  f.reset(SensorModel::kinect_qvga());
  f.depth[0] = f.depth[1] = 1.0f;
  f.motion[1] = 1;
  f.motion[2] = 1;  // moving but no return: still marked
  const Picture p = motion_picture(f);
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 240);
  const Rgb8 grey = pixel(p, 0, 0);
  EXPECT_EQ(grey[0], grey[1]);
  EXPECT_EQ(grey[1], grey[2]);
  EXPECT_GT(grey[0], 0);
  const Rgb8 moving = pixel(p, 1, 0);
  EXPECT_GT(moving[0], moving[1]);
  EXPECT_EQ(moving[1], moving[2]);
  EXPECT_GT(pixel(p, 2, 0)[0], 0);
  EXPECT_EQ(pixel(p, 3, 0), (Rgb8{0, 0, 0}));
}

TEST(Preview, SideBySide) {
  Picture a{2, 3, std::vector<std::uint8_t>(18, 10)};
  Picture b{4, 3, std::vector<std::uint8_t>(36, 20)};
  const Picture s = side_by_side({a, b});
  EXPECT_EQ(s.width, 6);
  EXPECT_EQ(s.height, 3);
  EXPECT_EQ(pixel(s, 1, 2), (Rgb8{10, 10, 10}));
  EXPECT_EQ(pixel(s, 2, 2), (Rgb8{20, 20, 20}));
  EXPECT_EQ(side_by_side({}).width, 0);
  Picture c{1, 2, std::vector<std::uint8_t>(6)};
  EXPECT_THROW(side_by_side({a, c}), std::invalid_argument);
}

TEST(Preview, PreviewPngHasFourPanels) {
  Frame f;
  f.reset(SensorModel::kinect_qvga());
  for (std::size_t i = 0; i < f.size(); i += 3) {
    f.depth[i] = 1.0f + static_cast<float>(i % 320) / 100.0f;
    f.instance_id[i] = static_cast<std::uint16_t>(1 + i % 5);
    f.rgb[i] = {200, 100, 0};
  }
  const fs::path file =
      fs::temp_directory_path() / ("kinsim_preview_" + std::to_string(::getpid())) / "p.png";
  write_preview_png(file, f);
  const PngImage img = read_png(file);
  EXPECT_EQ(img.width, 4 * 320);
  EXPECT_EQ(img.height, 240);
  EXPECT_EQ(img.channels, 3);
  // Pixel 0 of the colour panel carries the frame's rgb.
  EXPECT_EQ(img.samples[3 * 320], 200);
  EXPECT_EQ(img.samples[3 * 320 + 1], 100);
  fs::remove_all(file.parent_path());
}

}  // namespace
}  // namespace kinsim
