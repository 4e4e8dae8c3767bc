#pragma once
/// The light a row of surface points sends towards the IR camera before speckle, optics and
/// sensor: ambient IR on every surface, plus the projector's pattern on the points it lights,
/// dimmed by the squared distance to the projector and the cosine of incidence. One vectorized
/// loop per row (the IR image's largest step); the same numbers, point by point, as
///   rho ambient + rho max(0, n . (p_proj - p)) / |p_proj - p| / |p_proj - p|^2 pattern(u - fb/z)

#include "render/frame/frame.hpp"
#include "render/noise/structured_light/speckle_pattern.hpp"

namespace kinsim {

/// Row v of `frame` (matching resolution: depth NaN where the projector does not light the
/// point, gt_depth NaN where there is no surface) into out[0, width): 0 where no surface.
void projector_irradiance_row(const Frame& frame, const float* reflectance,
                              const SpecklePattern& pattern, float fb, float ambient, int v,
                              float* out);

}  // namespace kinsim
