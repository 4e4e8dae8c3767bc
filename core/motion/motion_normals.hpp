#pragma once
/// Normals for the motion test: the fast (integral-image) method, with the image border filled.

#include "core/cloud/organized_cloud.hpp"
#include "core/normals/normal_estimation.hpp"

namespace kinsim::core {

/// Fast normals of `cloud` (options.method is ignored) where the border, which the fast method
/// leaves NaN for normal_smoothing_size pixels, gets normals too: the cloud is padded by
/// mirroring its rows and columns at the edge (pixel -1 repeats pixel 0, -2 pixel 1, ...), so a
/// border pixel's window holds the one-sided neighbourhood twice. A plane stays exact; a
/// moving object cut by the image edge keeps its normals, which the turn test needs.
NormalCloud estimate_motion_normals(const OrganizedCloud& cloud, const NormalOptions& options);

}  // namespace kinsim::core
