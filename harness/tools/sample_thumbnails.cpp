#include "harness/tools/sample_thumbnails.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "core/io/pcd_cloud.hpp"
#include "render/io/png_io.hpp"
#include "render/io/preview.hpp"

namespace kinsim::harness {

namespace {

namespace fs = std::filesystem;

/// Every step-th pixel of every step-th row: a thumbnail keeps the frame's label values and
/// depths as they are (averaging would invent labels and blur depth edges).
struct Grid {
  int width = 0, height = 0, step = 1;
  std::size_t source(int x, int y, int source_width) const {
    return static_cast<std::size_t>(y * step) * static_cast<std::size_t>(source_width) +
           static_cast<std::size_t>(x * step);
  }
};

Grid thumbnail_grid(int width, int height) {
  Grid g;
  g.step = std::max(1, width / 160);
  g.width = width / g.step;
  g.height = height / g.step;
  return g;
}

void write_picture(const fs::path& file, const Picture& p) {
  fs::create_directories(file.parent_path());
  write_png_rgb8(file, p.width, p.height, p.rgb.data());
}

/// `depth_at(i)` (metres, i a source pixel) on the grid, through the colour map.
template <typename DepthAt>
Picture depth_thumbnail(DepthAt depth_at, int source_width, const Grid& g, SensorModel sensor) {
  std::vector<float> depth(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height));
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      depth[static_cast<std::size_t>(y * g.width + x)] = depth_at(g.source(x, y, source_width));
  sensor.width = g.width;
  sensor.height = g.height;
  return depth_picture(depth, sensor);
}

Picture label_thumbnail(const core::PcdCloud& c, const Grid& g) {
  std::vector<std::uint16_t> ids(static_cast<std::size_t>(g.width) *
                                 static_cast<std::size_t>(g.height));
  if (!c.labels.empty())
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        ids[static_cast<std::size_t>(y * g.width + x)] =
            static_cast<std::uint16_t>(c.labels[g.source(x, y, c.width)]);
  return label_picture(ids, g.width, g.height);
}

Picture rgb_thumbnail(const core::PcdCloud& c, const Grid& g) {
  Picture p{g.width, g.height, {}};
  p.rgb.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height) * 3, 0);
  if (c.rgb.empty()) return p;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const std::uint32_t v = c.rgb[g.source(x, y, c.width)];  // PCL's packing: 0x(AA)RRGGBB
      std::uint8_t* out = &p.rgb[3 * static_cast<std::size_t>(y * g.width + x)];
      out[0] = static_cast<std::uint8_t>(v >> 16);
      out[1] = static_cast<std::uint8_t>(v >> 8);
      out[2] = static_cast<std::uint8_t>(v);
    }
  return p;
}

}  // namespace

std::vector<Thumbnail> write_sample_thumbnails(const fs::path& root, const std::string& frame_pcd,
                                               const SensorModel& sensor) {
  const core::PcdCloud cloud = core::read_pcd((root / frame_pcd).string());
  if (cloud.height <= 1) throw std::runtime_error(frame_pcd + ": not an organized frame");
  const Grid grid = thumbnail_grid(cloud.width, cloud.height);
  const std::string stem = "browse/" + frame_pcd.substr(0, frame_pcd.size() - 4);
  const std::vector<Thumbnail> out = {
      {"depth", stem + ".depth.png"}, {"labels", stem + ".labels.png"}, {"rgb", stem + ".rgb.png"}};
  const auto z = [&cloud](std::size_t i) { return cloud.points[i].z(); };
  write_picture(root / out[0].path, depth_thumbnail(z, cloud.width, grid, sensor));
  write_picture(root / out[1].path, label_thumbnail(cloud, grid));
  write_picture(root / out[2].path, rgb_thumbnail(cloud, grid));
  return out;
}

std::vector<Thumbnail> write_bop_thumbnails(const fs::path& root, const BopSampleFiles& files,
                                            double depth_scale_mm, const SensorModel& sensor) {
  const PngImage png = read_png(root / files.depth);
  if (png.channels != 1) throw std::runtime_error(files.depth + ": not a one-channel depth image");
  const Grid grid = thumbnail_grid(png.width, png.height);
  const float metres_per_value = static_cast<float>(depth_scale_mm * 1e-3);
  const auto depth = [&](std::size_t i) {
    return png.samples[i] == 0 ? 0.0f : static_cast<float>(png.samples[i]) * metres_per_value;
  };
  std::vector<Thumbnail> out = {
      {"depth", "browse/" + files.depth.substr(0, files.depth.size() - 4) + ".depth.png"}};
  write_picture(root / out[0].path, depth_thumbnail(depth, png.width, grid, sensor));
  // The mask and the RGB image are pictures already: the page shows the dataset's own files.
  if (!files.mask_visib.empty()) out.push_back({"visible mask", files.mask_visib});
  if (!files.rgb.empty()) out.push_back({"rgb", files.rgb});
  return out;
}

}  // namespace kinsim::harness
