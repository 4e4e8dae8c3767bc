#pragma once
/// One image row of LateralJitter's resampling, as a loop the compiler vectorizes with gathers
/// (AVX-512 / AVX2 / baseline clones). It has a file of its own for its compile options (see
/// render/CMakeLists.txt), which would keep Eigen's packet functions from being inlined into
/// the Gaussian draws.

namespace kinsim {

/// Pixel (u, v) samples at (u + sigma du[u], v + sigma dv[u]): the surface of the nearest pixel
/// centre q of the clean frame (depth, packed xyz points and normals, width W, height H), at
/// the depth where the jittered ray meets q's tangent plane (q's own depth where that plane is
/// edge-on). Writes row v of the sampled depth, points and normals; NaN where q has no return.
void lateral_resample_row(int v, int W, int H, float sigma, float inv_fx, float inv_fy, float cx,
                          float cy, const float* du, const float* dv, const float* depth,
                          const float* points, const float* normals, float* out_depth,
                          float* out_points, float* out_normals);

}  // namespace kinsim
