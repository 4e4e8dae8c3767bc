#pragma once
/// 8-connected regions of a mask's non-zero pixels, in raster order of their first pixel.

#include <cstdint>
#include <vector>

namespace kinsim::core {

/// One region: its pixel indices are pixels[begin, end) of the labelling.
struct RegionSpan {
  std::size_t begin = 0, end = 0;
  std::size_t size() const { return end - begin; }
};

/// Finds the 8-connected regions of the non-zero pixels of the width x height `mask`, clears
/// (sets to 0) every pixel of a region with fewer than `min_pixels` pixels, and returns the
/// others as spans of `pixels`, which receives their pixel indices region after region. Flood
/// fill from each region's first pixel in raster order: one thread, the same result always.
/// The mask's values must stay below 0x80 (the fill marks visited pixels with that bit).
std::vector<RegionSpan> connected_regions(std::vector<std::uint8_t>& mask, int width, int height,
                                          int min_pixels, std::vector<int>& pixels);

}  // namespace kinsim::core
