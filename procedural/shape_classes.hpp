#pragma once
/// The primitive shape classes of local-feature recognition (Bedkowski et al.): plane, corner
/// (three planes), edge (two planes), cylinder, sphere, cone and torus, each drawn at one of
/// three sizes (about 15, 30 and 60 cm across, +-15%) so a classifier cannot key on scale.
/// Planes are 1 cm plates, so every shape is a closed solid. Model frame as the furniture's:
/// standing on z = 0, centred on the z axis, the side to look at towards +x.

#include <cstdint>
#include <string_view>

#include "render/mesh/model.hpp"

namespace kinsim::procedural {

enum class ShapeClass { kPlane, kCorner, kEdge, kCylinder, kSphere, kCone, kTorus };

/// "plane", "corner", ... to the class; false when `name` is not a shape class.
bool shape_class_from_name(std::string_view name, ShapeClass* out);
const char* shape_class_name(ShapeClass c);

/// The instance `seed` of a shape class. A sphere's part is exact for the caster.
Model build_shape(ShapeClass c, std::uint64_t seed);

}  // namespace kinsim::procedural
