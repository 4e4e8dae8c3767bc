#pragma once
/// Binary little-endian PLY point clouds (x y z [nx ny nz] [red green blue]), as MeshLab,
/// CloudCompare and Open3D read them. Writes are atomic.

#include <filesystem>

#include "render/mesh/point_set.hpp"

namespace kinsim {

void write_points_ply(const std::filesystem::path& file, const PointSet& points);

}  // namespace kinsim
