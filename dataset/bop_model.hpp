#pragma once
/// A dataset object as a BOP model: its mesh in the model frame (the object's frame, standing on
/// z = 0, which is also the world frame of its samples) in millimetres, with vertex normals and
/// colours, as binary little-endian PLY; and its models_info.json entry.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "render/mesh/triangle_mesh.hpp"
#include "render/scene/world.hpp"

namespace kinsim::bop {

struct BopModel {
  std::vector<Eigen::Vector3f> vertices;  ///< mm, model frame
  std::vector<Eigen::Vector3f> normals;   ///< unit, area-weighted over the vertex's triangles
  std::vector<Rgb8> colors;               ///< vertex colour, texture at the vertex, or base colour
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// The object's parts placed (scale included) and merged.
BopModel bop_model(const WorldObject& object);

/// The PLY file: x y z nx ny nz (float), red green blue (uchar); faces as uchar counts and int
/// indices, the property types bop_toolkit's load_ply reads.
std::string model_ply_bytes(const BopModel& model, const std::string& comment);

/// {"diameter", "min_x", "min_y", "min_z", "size_x", "size_y", "size_z"} in mm.
nlohmann::json model_info(const BopModel& model);

/// The largest distance between two vertices (bop_toolkit's calc_pts_diameter), exact.
double vertex_diameter(const std::vector<Eigen::Vector3f>& vertices);

}  // namespace kinsim::bop
