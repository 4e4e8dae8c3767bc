#include "render/io/preview.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "render/io/png_io.hpp"

namespace kinsim {

namespace {

using Lut = std::array<Rgb8, 256>;

inline std::uint8_t to_byte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

/// Turbo (Mikhailov, Google 2019) through its published degree-5 polynomial fit, sampled
/// once into 256 entries so per-pixel cost is one lookup.
Lut make_turbo() {
  Lut lut;
  for (int i = 0; i < 256; ++i) {
    const double x = i / 255.0;
    const double x2 = x * x, x3 = x2 * x, x4 = x2 * x2, x5 = x4 * x;
    const double r = 0.13572138 + 4.61539260 * x - 42.66032258 * x2 + 132.13108234 * x3 -
                     152.94239396 * x4 + 59.28637943 * x5;
    const double g = 0.09140261 + 2.19418839 * x + 4.84296658 * x2 - 14.18503333 * x3 +
                     4.27729857 * x4 + 2.82956604 * x5;
    const double b = 0.10667330 + 12.64194608 * x - 60.58204836 * x2 + 110.36276771 * x3 -
                     89.90310912 * x4 + 27.34824973 * x5;
    lut[static_cast<std::size_t>(i)] = {to_byte(r), to_byte(g), to_byte(b)};
  }
  return lut;
}

const Lut& turbo() {
  static const Lut lut = make_turbo();
  return lut;
}

/// Position of a valid depth within the sensor's range, in [0, 1]; negative when invalid.
inline float range_fraction(float d, float near, float inv_span) {
  if (!std::isfinite(d) || d <= 0.0f) return -1.0f;
  return std::clamp((d - near) * inv_span, 0.0f, 1.0f);
}

void check_size(std::size_t got, std::size_t want, const char* what) {
  if (got != want)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(got) + " values for " +
                                std::to_string(want) + " pixels");
}

Picture blank(int width, int height) {
  Picture p;
  p.width = width;
  p.height = height;
  p.rgb.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3, 0);
  return p;
}

/// A stable 32-bit mix (the murmur3 finaliser): neighbouring ids land far apart.
inline std::uint32_t mix(std::uint32_t h) {
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  h ^= h >> 16;
  return h;
}

/// Hue from the hash, with saturation and value kept high so no label is near black (the
/// colour of "no hit") or washed out.
Rgb8 label_color(std::uint16_t id) {
  const std::uint32_t h = mix(id);
  const double hue = (h & 0xffff) / 65536.0 * 6.0;
  const double s = 0.65 + 0.35 * ((h >> 16) & 0xff) / 255.0;
  const double v = 0.75 + 0.25 * ((h >> 24) & 0xff) / 255.0;
  const int sector = static_cast<int>(hue);
  const double f = hue - sector;
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r, g, b;
  switch (sector) {
    case 0:
      r = v, g = t, b = p;
      break;
    case 1:
      r = q, g = v, b = p;
      break;
    case 2:
      r = p, g = v, b = t;
      break;
    case 3:
      r = p, g = q, b = v;
      break;
    case 4:
      r = t, g = p, b = v;
      break;
    default:
      r = v, g = p, b = q;
      break;
  }
  return {to_byte(r), to_byte(g), to_byte(b)};
}

}  // namespace

Picture depth_picture(const std::vector<float>& depth, const SensorModel& sensor) {
  check_size(depth.size(), static_cast<std::size_t>(sensor.pixel_count()), "depth_picture");
  Picture p = blank(sensor.width, sensor.height);
  const float near = static_cast<float>(sensor.min_range);
  const float span = static_cast<float>(sensor.max_range - sensor.min_range);
  const float inv_span = span > 0.0f ? 1.0f / span : 0.0f;
  const Lut& lut = turbo();
  for (std::size_t i = 0; i < depth.size(); ++i) {
    const float f = range_fraction(depth[i], near, inv_span);
    if (f < 0.0f) continue;
    const Rgb8& c = lut[static_cast<std::size_t>(std::lround(f * 255.0f))];
    std::copy(c.begin(), c.end(), p.rgb.begin() + static_cast<std::ptrdiff_t>(3 * i));
  }
  return p;
}

Picture label_picture(const std::vector<std::uint16_t>& ids, int width, int height) {
  check_size(ids.size(), static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
             "label_picture");
  Picture p = blank(width, height);
  // Frames hold few distinct ids: memoise the last one instead of hashing every pixel.
  std::uint16_t last_id = 0;
  Rgb8 last_color{0, 0, 0};
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] == 0) continue;
    if (ids[i] != last_id) {
      last_id = ids[i];
      last_color = label_color(last_id);
    }
    std::copy(last_color.begin(), last_color.end(),
              p.rgb.begin() + static_cast<std::ptrdiff_t>(3 * i));
  }
  return p;
}

Picture motion_picture(const Frame& frame) {
  const std::size_t n = static_cast<std::size_t>(frame.sensor.pixel_count());
  check_size(frame.depth.size(), n, "motion_picture depth");
  check_size(frame.motion.size(), n, "motion_picture motion");
  Picture p = blank(frame.width(), frame.height());
  const float near = static_cast<float>(frame.sensor.min_range);
  const float span = static_cast<float>(frame.sensor.max_range - frame.sensor.min_range);
  const float inv_span = span > 0.0f ? 1.0f / span : 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    const float f = range_fraction(frame.depth[i], near, inv_span);
    // Near is bright; the grey never reaches black so far surfaces stay distinct from holes.
    const int grey = f < 0.0f ? 0 : static_cast<int>(std::lround(230.0f - 180.0f * f));
    std::uint8_t* px = &p.rgb[3 * i];
    if (frame.motion[i]) {
      // Half red, half the depth grey: the shape under the mask stays visible.
      px[0] = static_cast<std::uint8_t>((255 + grey) / 2);
      px[1] = px[2] = static_cast<std::uint8_t>(grey / 2);
    } else {
      px[0] = px[1] = px[2] = static_cast<std::uint8_t>(grey);
    }
  }
  return p;
}

Picture side_by_side(const std::vector<Picture>& pictures) {
  Picture out;
  if (pictures.empty()) return out;
  out.height = pictures.front().height;
  for (const Picture& p : pictures) {
    if (p.height != out.height)
      throw std::invalid_argument("side_by_side: pictures differ in height");
    check_size(p.rgb.size(),
               static_cast<std::size_t>(p.width) * static_cast<std::size_t>(p.height) * 3,
               "side_by_side");
    out.width += p.width;
  }
  out.rgb.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 3);
  const std::size_t out_row = static_cast<std::size_t>(out.width) * 3;
  std::size_t x0 = 0;
  for (const Picture& p : pictures) {
    const std::size_t row = static_cast<std::size_t>(p.width) * 3;
    for (std::size_t y = 0; y < static_cast<std::size_t>(out.height); ++y)
      std::copy_n(p.rgb.begin() + static_cast<std::ptrdiff_t>(y * row), row,
                  out.rgb.begin() + static_cast<std::ptrdiff_t>(y * out_row + x0));
    x0 += row;
  }
  return out;
}

void write_preview_png(const std::filesystem::path& file, const Frame& frame) {
  const std::size_t n = static_cast<std::size_t>(frame.sensor.pixel_count());
  check_size(frame.rgb.size(), n, "write_preview_png rgb");
  Picture colour;
  colour.width = frame.width();
  colour.height = frame.height();
  colour.rgb.resize(n * 3);
  for (std::size_t i = 0; i < n; ++i)
    std::copy(frame.rgb[i].begin(), frame.rgb[i].end(),
              colour.rgb.begin() + static_cast<std::ptrdiff_t>(3 * i));
  const Picture all = side_by_side({depth_picture(frame.depth, frame.sensor), colour,
                                    label_picture(frame.instance_id, frame.width(), frame.height()),
                                    motion_picture(frame)});
  write_png_rgb8(file, all.width, all.height, all.rgb.data());
}

}  // namespace kinsim
