#include "render/noise/pixel_stages.hpp"

#include <cfloat>
#include <cmath>
#include <cstring>

#include "common/simd.hpp"
#include "render/frame/frame.hpp"
#include "render/noise/noise_geometry.hpp"

namespace kinsim {

namespace {

static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "points are packed xyz");

/// std::isfinite as a comparison, which vectorizes.
inline bool finite(float x) {
  return std::abs(x) <= FLT_MAX;
}

/// The row loops, with the stage switches as constants: a loop-invariant switch in a select
/// keeps GCC from vectorizing, so each clone below gets one copy per combination. The loops
/// read the stages' parameters from locals: stores through the row pointers could otherwise
/// alias them and force a reload after every store.
template <bool kAxial, bool kQuantize>
inline __attribute__((always_inline)) void noisy_depth_loop(
    const AxialNoise& axial, float lattice, const float* __restrict level_depth, int level_count,
    float grazing_from, int width, const float* __restrict depth, const float* __restrict points,
    const float* __restrict normals, const float* __restrict deviate, float* __restrict z_out,
    std::uint8_t* __restrict scalar) {
  for (int u = 0; u < width; ++u) {
    const float z0 = depth[u];
    const Eigen::Vector3f p(points[3 * u], points[3 * u + 1], points[3 * u + 2]);
    const Eigen::Vector3f n(normals[3 * u], normals[3 * u + 1], normals[3 * u + 2]);
    const float cos_theta = cos_incidence(n, p);
    const float z1 = kAxial ? axial.perturb(z0, cos_theta, deviate[u]) : z0;
    // quantize(): the table's level, or the scalar path for levels beyond it.
    const int level = DisparityQuantizer::level_of(z1, lattice);
    const bool in_table = (level >= 0) & (level < level_count);
    // Index 0 outside the table, as a mask: GCC vectorizes this gather, not a select's.
    const float tabled = level_depth[level & -int(in_table)];
    const float z2 = kQuantize ? (z1 > 0 ? tabled : Frame::kInvalid) : z1;
    const bool beyond_table = kQuantize & (z1 > 0) & !in_table;
    z_out[u] = z2;
    scalar[u] = finite(z0) & (beyond_table | (cos_theta < grazing_from));
  }
}

KINSIM_SIMD_CLONES
void noisy_depth_row(const AxialNoise axial, bool axial_on, bool quantize_on, float lattice,
                     const float* __restrict level_depth, int level_count, float grazing_from,
                     int width, const float* __restrict depth, const float* __restrict points,
                     const float* __restrict normals, const float* __restrict deviate,
                     float* __restrict z_out, std::uint8_t* __restrict scalar) {
  if (axial_on && quantize_on)
    noisy_depth_loop<true, true>(axial, lattice, level_depth, level_count, grazing_from, width,
                                 depth, points, normals, deviate, z_out, scalar);
  else if (axial_on)
    noisy_depth_loop<true, false>(axial, lattice, level_depth, level_count, grazing_from, width,
                                  depth, points, normals, deviate, z_out, scalar);
  else if (quantize_on)
    noisy_depth_loop<false, true>(axial, lattice, level_depth, level_count, grazing_from, width,
                                  depth, points, normals, deviate, z_out, scalar);
  else
    noisy_depth_loop<false, false>(axial, lattice, level_depth, level_count, grazing_from, width,
                                   depth, points, normals, deviate, z_out, scalar);
}

/// Float storage read as its bits (allowed by may_alias): a select between a stored value and
/// NaN vectorizes as a mask on the bits, where the float select does not.
typedef std::uint32_t __attribute__((may_alias)) FloatBits;

template <bool kDropouts, bool kRange>
inline __attribute__((always_inline)) void report_loop(
    float min_range, float max_range, int width, const float* __restrict z_in,
    const std::uint8_t* __restrict failed, const float* __restrict ray_x, float ray_y,
    float* __restrict depth, float* __restrict points, FloatBits* __restrict normals) {
  const float nan = Frame::kInvalid;
  FloatBits nan_bits;
  std::memcpy(&nan_bits, &nan, sizeof nan);
  for (int u = 0; u < width; ++u) {
    const float z0 = depth[u], zn = z_in[u];
    // Bitwise & and |: short-circuits would be branches, which the vectorizer refuses.
    const bool out_of_range = kRange & !((zn >= min_range) & (zn <= max_range));
    const bool dropped = kDropouts & ((failed[u] != 0) | out_of_range);
    const float kept = dropped ? nan : zn;
    const float z = finite(z0) ? kept : z0;
    depth[u] = z;
    const bool ok = finite(z);
    // Eigen::Vector3f(ray_x, ray_y, 1) * z; 1 * z is z.
    const float px = ray_x[u] * z, py = ray_y * z;
    points[3 * u] = ok ? px : nan;
    points[3 * u + 1] = ok ? py : nan;
    points[3 * u + 2] = ok ? z : nan;
    const FloatBits keep = ok ? ~FloatBits(0) : FloatBits(0);
    for (int k = 0; k < 3; ++k)
      normals[3 * u + k] = (normals[3 * u + k] & keep) | (nan_bits & ~keep);
  }
}

KINSIM_SIMD_CLONES
void report_row(bool dropouts_on, bool range_on, float min_range, float max_range, int width,
                const float* __restrict z_in, const std::uint8_t* __restrict failed,
                const float* __restrict ray_x, float ray_y, float* __restrict depth,
                float* __restrict points, FloatBits* __restrict normals) {
  if (dropouts_on && range_on)
    report_loop<true, true>(min_range, max_range, width, z_in, failed, ray_x, ray_y, depth, points,
                            normals);
  else if (dropouts_on)
    report_loop<true, false>(min_range, max_range, width, z_in, failed, ray_x, ray_y, depth, points,
                             normals);
  else
    report_loop<false, false>(min_range, max_range, width, z_in, failed, ray_x, ray_y, depth,
                              points, normals);
}

}  // namespace

void PixelStages::noisy_depth(int width, const float* depth, const Eigen::Vector3f* points,
                              const Eigen::Vector3f* normals, const float* deviate, float* z,
                              std::uint8_t* scalar) const {
  static const float kNoLevels[1] = {0.f};
  const bool table = quantize_on && levels && !levels->depth.empty();
  noisy_depth_row(axial, axial_on, quantize_on, table ? levels->lattice : 1.f,
                  table ? levels->depth.data() : kNoLevels, table ? int(levels->depth.size()) : 0,
                  dropouts_on ? grazing_from : -2.f, width, depth, points->data(), normals->data(),
                  deviate, z, scalar);
}

void PixelStages::report(int width, const float* z, const std::uint8_t* failed, const float* ray_x,
                         float ray_y, float* depth, Eigen::Vector3f* points,
                         Eigen::Vector3f* normals) const {
  report_row(dropouts_on, range_on, min_range, max_range, width, z, failed, ray_x, ray_y, depth,
             points->data(), reinterpret_cast<FloatBits*>(normals->data()));
}

}  // namespace kinsim
