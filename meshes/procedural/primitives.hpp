#pragma once
/// Tessellated primitives, centred at their local origin (the scene schema's conventions).
/// Curved surfaces are tessellated finely enough that the chord error stays below
/// `kChordTolerance`, so rasterized and ray-cast depth agree to well under a millimetre.

#include <Eigen/Core>

#include "render/mesh/triangle_mesh.hpp"

namespace kinsim::primitives {

constexpr double kChordTolerance = 2e-4;  ///< m

/// Rectangle sx x sy in the local x-y plane, normal +z.
TriangleMesh plane(double sx, double sy);
/// Axis-aligned box of the given edge lengths.
TriangleMesh box(const Eigen::Vector3d& size);
/// UV sphere.
TriangleMesh sphere(double radius);
/// Capped cylinder, axis along local z, from -height/2 to +height/2.
TriangleMesh cylinder(double radius, double height);
/// Capped cone, base at -height/2 (radius), apex at +height/2.
TriangleMesh cone(double radius, double height);
/// Torus around local z.
TriangleMesh torus(double major_radius, double minor_radius);

/// Segments needed around a circle of `radius` for a chord error below kChordTolerance,
/// clamped to [12, 512].
int segments_for_radius(double radius);

}  // namespace kinsim::primitives
