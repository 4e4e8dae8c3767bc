#pragma once
/// How the surface around a point bends at several scales (r, 2 r, 4 r): what tells a
/// cylinder from a cone from a torus when a 4 cm PFH patch of each bends alike.
///  - cylinder: one principal curvature k1 (k2 ~ 0), normals on a great circle of the unit
///    sphere (their plane passes through its centre);
///  - cone: k2 ~ 0 too, but the normals keep a constant angle to the axis, so they lie on a
///    small circle: the plane through their tips stands sin(half angle) off the centre;
///  - sphere: k1 = k2, normals spread over a cap (no plane);
///  - torus: two curvatures, and at 2-4 r the tube's axis bends, so the normals leave any
///    circle.
/// Per scale: the points' covariance eigenvalues λ0, λ1 over their sum; the normals'
/// scatter eigenvalues (ascending); the offset of the plane fitted to the normal tips from the
/// sphere's centre; the principal curvatures of a quadric fit in the point's tangent frame as
/// k1 · radius (k1 the larger in magnitude) and k2 / k1.

#include <array>
#include <cstddef>

#include "core/features/descriptors.hpp"

namespace kinsim::recognition {

constexpr std::size_t kShapeValuesPerScale = 8;
constexpr std::size_t kShapeScales = 5;  ///< r, 2 r, 4 r, 8 r, 16 r
constexpr std::size_t kMultiScaleShapeValues = kShapeValuesPerScale * kShapeScales;

using MultiScaleShape = std::array<float, kMultiScaleShapeValues>;

/// The values of point `index` (valid, finite normal) with base radius `radius`. On an
/// organized search each scale scans its pixel window with a stride that keeps about 17 x 17
/// samples, so the cost and the values do not grow with the resolution; other searches use
/// every neighbour. Zeros where a scale holds fewer than 6 points.
MultiScaleShape multiscale_shape(const core::DescriptorInput& in, int index, float radius);

}  // namespace kinsim::recognition
