#pragma once
/// Tessellated primitives, centred at their local origin (the scene schema's conventions).
/// Curved surfaces are tessellated so that every edge around a ring (and, for the sphere, along
/// a meridian) keeps its chord error, the gap between edge and true surface, below
/// `kChordTolerance`. Triangle interiors sag further: a sphere quad's diagonal spans about
/// sqrt(2) ring steps, so its midpoint lies about twice the tolerance (0.4 mm) inside the
/// surface. Along a viewing ray that gap grows as 1 / cos(incidence angle), so depth from the
/// tessellation and from an exact surface (the caster's analytic sphere) agree to a fraction
/// of a millimetre facing the camera but differ by millimetres or more near silhouettes.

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
