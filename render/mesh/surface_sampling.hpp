#pragma once
/// Mesh to point cloud (KTH thesis §4.3): vertices with their texture colour, or points
/// sampled uniformly over the surface.

#include <cstdint>

#include "render/mesh/model.hpp"
#include "render/mesh/point_set.hpp"

namespace kinsim {

/// Every vertex of every part in the model frame (at time 0), coloured by bilinear lookup of
/// the part's texture at the vertex UV (else vertex colour, else base colour), with the
/// area-weighted vertex normal.
PointSet model_vertices(const Model& model);

/// `count` points uniformly distributed over the surface (triangles chosen with probability
/// proportional to area, uniform barycentric inside), coloured as Embree hits are coloured.
/// Deterministic for a given seed.
PointSet sample_surface(const Model& model, std::size_t count, std::uint64_t seed);

}  // namespace kinsim
