#include "render/noise/structured_light/projector_irradiance.hpp"

#include <cfloat>
#include <cmath>

#include "common/simd.hpp"

namespace kinsim {

namespace {

static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "points are packed xyz");

/// Every branch of the per-point formula as a select, so that the loop vectorizes (gathers
/// from the pattern row on AVX2 and AVX-512). Sums in Eigen's order for 3-vectors (its
/// unrolled reduction halves the range: x + (y + z)), so the result is bit for bit the scalar
/// formula's on Eigen vectors.
KINSIM_SIMD_CLONES
void irradiance_loop(int width, const float* __restrict gt_depth, const float* __restrict depth,
                     const float* __restrict points, const float* __restrict normals,
                     const float* __restrict reflectance, const float* __restrict pattern_row,
                     float first_column, float last_sample, float fb, float baseline, float ambient,
                     float* __restrict out) {
  constexpr float kSamples = float(SpecklePattern::kOversampling);
  for (int u = 0; u < width; ++u) {
    const float rho = reflectance[u], z = depth[u];
    const float px = points[3 * u], py = points[3 * u + 1], pz = points[3 * u + 2];
    const float nx = normals[3 * u], ny = normals[3 * u + 1], nz = normals[3 * u + 2];
    const float tx = baseline - px, ty = 0.f - py, tz = 0.f - pz;
    const float d2 = tx * tx + (ty * ty + tz * tz);
    const float dot = nx * tx + (ny * ty + nz * tz);
    const float cos_p = (0.f < dot ? dot : 0.f) / std::sqrt(d2);
    // The pattern's column u - f b / z, linearly between its samples; 0 outside them.
    const float x = (float(u) - fb / z - first_column) * kSamples;
    const bool lit = std::abs(z) <= FLT_MAX;  // finite: the projector reaches the point
    const bool inside = lit & (x >= 0.f) & (x < last_sample);
    const int i = inside ? int(x) : 0;
    const float t = x - float(i);
    const float a = pattern_row[i], b = pattern_row[i + 1];
    const float pattern = inside ? a + t * (b - a) : 0.f;
    const float signal = lit ? rho * ambient + rho * cos_p / d2 * pattern : rho * ambient;
    out[u] = std::abs(gt_depth[u]) <= FLT_MAX ? signal : 0.f;
  }
}

}  // namespace

void projector_irradiance_row(const Frame& frame, const float* reflectance,
                              const SpecklePattern& pattern, float fb, float ambient, int v,
                              float* out) {
  const int W = frame.width();
  const std::size_t row = std::size_t(v) * std::size_t(W);
  if (v < 0 || v >= pattern.rows()) {  // a pattern row always exists for a matching image
    for (int u = 0; u < W; ++u) out[u] = 0.f;
    return;
  }
  irradiance_loop(W, frame.gt_depth.data() + row, frame.depth.data() + row,
                  frame.points[row].data(), frame.normals[row].data(), reflectance + row,
                  pattern.row(v), float(pattern.first_column()), float(pattern.row_samples() - 1),
                  fb, float(frame.sensor.baseline), ambient, out);
}

}  // namespace kinsim
