#pragma once
/// PCL's packed colour word, shared by the PCD writer and the ROS bag's PointCloud2 so that a
/// point's colour has the same bits in both.

#include <cstdint>

#include "render/mesh/triangle_mesh.hpp"

namespace kinsim {

/// b, g, r, a in memory, i.e. a << 24 | r << 16 | g << 8 | b, alpha 255 as PCL's point
/// constructors set it.
inline std::uint32_t pack_rgba(const Rgb8& c) {
  return 0xff000000u | (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2];
}

}  // namespace kinsim
