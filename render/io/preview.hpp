#pragma once
/// Pictures for people: depth as a colour map, labels as distinct colours, motion over depth.

#include <filesystem>
#include <vector>

#include "render/frame/frame.hpp"

namespace kinsim {

/// An 8-bit RGB picture.
struct Picture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3
};

/// Depth through a perceptual colour map (turbo) over [min_range, max_range]; black = invalid.
Picture depth_picture(const std::vector<float>& depth, const SensorModel& sensor);
/// Each id a distinct, stable colour; 0 black.
Picture label_picture(const std::vector<std::uint16_t>& ids, int width, int height);
/// Grey depth with the motion mask in red on top.
Picture motion_picture(const Frame& frame);
/// Pictures side by side, left to right, same height.
Picture side_by_side(const std::vector<Picture>& pictures);

/// depth | rgb | instance labels | motion overlay, written as one PNG.
void write_preview_png(const std::filesystem::path& file, const Frame& frame);

}  // namespace kinsim
