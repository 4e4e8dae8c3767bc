#include "core/motion/connected_regions.hpp"

#include <cstring>

namespace kinsim::core {

namespace {
constexpr std::uint8_t kVisited = 0x80;
}

std::vector<RegionSpan> connected_regions(std::vector<std::uint8_t>& mask, int width, int height,
                                          int min_pixels, std::vector<int>& pixels) {
  std::vector<RegionSpan> regions;
  pixels.clear();
  std::uint8_t* const m = mask.data();
  const std::size_t n = std::size_t(width) * std::size_t(height);
  std::size_t i = 0;
  while (i < n) {
    // Moving pixels are few: skip empty stretches a word at a time.
    if (i + 8 <= n) {
      std::uint64_t word;
      std::memcpy(&word, m + i, 8);
      if (word == 0) {
        i += 8;
        continue;
      }
    }
    if (m[i] == 0 || (m[i] & kVisited)) {
      ++i;
      continue;
    }
    // Breadth-first fill; `pixels` past `begin` is the queue and, afterwards, the region.
    RegionSpan span{pixels.size(), 0};
    m[i] |= kVisited;
    pixels.push_back(int(i));
    for (std::size_t q = span.begin; q < pixels.size(); ++q) {
      const int p = pixels[q];
      const int v = p / width, u = p - v * width;
      const int v0 = v > 0 ? v - 1 : v, v1 = v + 1 < height ? v + 1 : v;
      const int u0 = u > 0 ? u - 1 : u, u1 = u + 1 < width ? u + 1 : u;
      for (int y = v0; y <= v1; ++y)
        for (int x = u0; x <= u1; ++x) {
          const int k = y * width + x;
          if (m[k] != 0 && !(m[k] & kVisited)) {
            m[k] |= kVisited;
            pixels.push_back(k);
          }
        }
    }
    span.end = pixels.size();
    if (span.size() >= std::size_t(min_pixels)) {
      regions.push_back(span);
    } else {
      for (std::size_t q = span.begin; q < span.end; ++q) m[pixels[q]] = 0;
      pixels.resize(span.begin);
    }
    ++i;
  }
  // Kept pixels stay marked until the scan is over, so no region is filled twice.
  for (const int p : pixels) m[p] &= std::uint8_t(~kVisited);
  return regions;
}

}  // namespace kinsim::core
