#pragma once
/// Household objects for tabletop recognition (KTH §5.2): the trained classes mug, bowl, box,
/// can and bottle, and distractors of other shapes (ball, funnel, ring) that no recognizer is
/// trained on. Each instance draws its dimensions from the ranges of real objects, seeded, so
/// training and test instances differ; z up, standing on z = 0 at the origin.

#include <cstdint>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "render/mesh/model.hpp"

namespace kinsim::procedural {

/// mug, bowl, box, can, bottle, then the distractors ball, funnel, ring.
const std::vector<std::string_view>& household_object_names();
bool is_household_object(std::string_view name);
/// Instance `seed` of the household object `name`; throws std::invalid_argument for another
/// name.
Model build_household_object(std::string_view name, std::uint64_t seed);

/// The closed surface swept by the (radius, height) polyline `profile` turning about z. The
/// profile starts and ends on the axis (radius 0) and runs counter-clockwise in the (r, z)
/// half plane, so the faces point outwards; a profile that dips back down inside (a cup's
/// inner wall) makes an open vessel.
TriangleMesh lathe(const std::vector<Eigen::Vector2d>& profile);

}  // namespace kinsim::procedural
