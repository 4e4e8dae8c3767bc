/// pair_features (pair_features.cpp) lane by lane. Eigen evaluates PCL's Vector4f dot products
/// as (x·x' + z·z') + (y·y' + w·w') with w·w' = +0, so dot4 below adds the + 0.0f too: it turns
/// a −0 partial sum into +0 exactly as PCL does, and the sign of a zero decides atan2 at ±π.

#include "core/features/pair_bins.hpp"

#include <cmath>
#include <vector>

#include "common/simd.hpp"
#include "core/features/descriptor_detail.hpp"
#include "core/features/descriptors.hpp"

namespace kinsim::core::detail {

namespace {

inline float dot4(float ax, float ay, float az, float bx, float by, float bz) {
  return (ax * bx + az * bz) + (ay * by + 0.0f);
}

/// acosf(a) > acosf(b) is decided by b > a (acos falls with slope at least 1 on [0, 1]) once
/// |a − b| exceeds both results' rounding (glibc's acosf is within 1 ulp, 1.2e-7 below π/2):
/// 1e-6 leaves a wide margin.
constexpr float kSwapMargin = 1e-6f;

/// atan(a) on [0, 1] within 1.2e-5 in float (Abramowitz & Stegun 4.4.49).
inline float atan_unit(float a) {
  const float s = a * a;
  return a *
         (0.9998660f + s * (-0.3302995f + s * (0.1801410f + s * (-0.0851330f + s * 0.0208351f))));
}

/// How close (in bins) a feature's scaled value may come to an integer before the pair takes
/// the exact path. f1 from the polynomial: its error (≤ 2.1e-5 bins at 11 subdivisions), float
/// rounding and atan2f's own error stay far below 2e-4. f2, f3 are PCL's values, scaled in float
/// instead of double: two roundings, below 1.4e-6 bins.
constexpr float kAngleEdgeMargin = 2e-4f;
constexpr float kCosineEdgeMargin = 1e-5f;

/// Which point of a pair bin_codes takes as the source: PCL's choice, knowing that the first
/// point is PCL's first (so a tie keeps it) or not, where lanes whose choice is uncertain are
/// flagged and computed with the first point as the source; or the second point.
enum class SourceChoice { kPclFirstKnown, kPclFirstUnknown, kSecond };

/// Uncertain lanes: a flag on the plain code, or this code for a pair without a feature in the
/// first point's frame (no plain code has 0xff in its low byte).
constexpr std::int32_t kUndecided = 1 << 24;
constexpr std::int32_t kUndecidedNoFeature = kUndecided | 0xffffff;

/// ⌊t⌋ clamped to [0, bins − 1], and whether t lies within `margin` of an integer (the ends
/// included: rare, and the exact path is right there too).
inline std::int32_t scaled_bin(float t, float bins, float margin, bool& near_edge) {
  const float clamped = t < bins - 1.0f ? t : bins - 1.0f;
  const std::int32_t b = t > 0.0f ? std::int32_t(clamped) : 0;
  const float frac = t - std::floor(t);
  near_edge = (frac < margin) | (frac > 1.0f - margin);
  return b;
}

template <PairHistogram kHistogram, SourceChoice kChoice>
[[gnu::always_inline]] inline void bin_codes(const PairSource& source, const PairTargets& targets,
                                             std::size_t count, std::int32_t* codes) {
  constexpr bool kPcl = kChoice != SourceChoice::kSecond;
  constexpr float kBins = float(subdivisions(kHistogram));
  const float px = source.x, py = source.y, pz = source.z;
  const float n1x = source.nx, n1y = source.ny, n1z = source.nz;
  const float* __restrict tx = targets.x;
  const float* __restrict ty = targets.y;
  const float* __restrict tz = targets.z;
  const float* __restrict tnx = targets.nx;
  const float* __restrict tny = targets.ny;
  const float* __restrict tnz = targets.nz;
  for (std::size_t j = 0; j < count; ++j) {
    const float n2x = tnx[j], n2y = tny[j], n2z = tnz[j];
    const float dx = tx[j] - px, dy = ty[j] - py, dz = tz[j] - pz;
    const float f4 = std::sqrt(dot4(dx, dy, dz, dx, dy, dz));
    const float a1 = dot4(n1x, n1y, n1z, dx, dy, dz) / f4;
    const float a2 = dot4(n2x, n2y, n2z, dx, dy, dz) / f4;
    const float g1 = std::fabs(a1), g2 = std::fabs(a2);
    /// Equal cosines tie in PCL too, keeping its first point as the source. NaN (a missing
    /// normal, f4 = 0) is undecided.
    bool decided = (std::fabs(g1 - g2) > kSwapMargin) & (g1 <= 1.0f) & (g2 <= 1.0f);
    if constexpr (kChoice == SourceChoice::kPclFirstKnown) decided = decided | (g1 == g2);
    const bool swap = kPcl ? decided & (g2 > g1) : true;
    /// The Darboux frame of the source s: d is e = ±d, u = s, v = e × s / |e × s|, w = s × v.
    const float sx = swap ? n2x : n1x, sy = swap ? n2y : n1y, sz = swap ? n2z : n1z;
    const float ux = swap ? n1x : n2x, uy = swap ? n1y : n2y, uz = swap ? n1z : n2z;
    const float ex = swap ? -dx : dx, ey = swap ? -dy : dy, ez = swap ? -dz : dz;
    const float f3 = swap ? -a2 : a1;
    float vx = ey * sz - ez * sy, vy = ez * sx - ex * sz, vz = ex * sy - ey * sx;
    const float v_norm = std::sqrt(dot4(vx, vy, vz, vx, vy, vz));
    vx = vx / v_norm, vy = vy / v_norm, vz = vz / v_norm;
    const float wx = sy * vz - sz * vy, wy = sz * vx - sx * vz, wz = sx * vy - sy * vx;
    const float f2 = dot4(vx, vy, vz, ux, uy, uz);
    const float at_y = dot4(wx, wy, wz, ux, uy, uz);
    const float at_x = dot4(sx, sy, sz, ux, uy, uz);

    /// f1 ≈ atan2(at_y, at_x), with the sign of at_y as atan2 takes it (±0 included).
    const float ax = std::fabs(at_x), ay = std::fabs(at_y);
    const float lo = ax < ay ? ax : ay, hi = ax < ay ? ay : ax;
    float angle = atan_unit(lo / hi);
    angle = ay > ax ? 1.57079633f - angle : angle;
    angle = at_x < 0.0f ? 3.14159265f - angle : angle;
    const float f1 = std::copysign(angle, at_y);

    bool near1, near2, near3;
    const std::int32_t b1 =
        scaled_bin((f1 + 3.14159265f) * (kBins * 0.159154943f), kBins, kAngleEdgeMargin, near1);
    const std::int32_t b2 =
        scaled_bin((f2 + 1.0f) * (kBins * 0.5f), kBins, kCosineEdgeMargin, near2);
    const std::int32_t b3 =
        scaled_bin((f3 + 1.0f) * (kBins * 0.5f), kBins, kCosineEdgeMargin, near3);

    /// Integer arithmetic rather than combined conditions: GCC 12 vectorizes selects on single
    /// comparisons, not on booleans combined from comparisons of different types.
    const std::int32_t undecided = kPcl ? (decided ? 0 : kUndecided) : 0;
    const std::int32_t no_feature = undecided == 0 ? kNoFeature : kUndecidedNoFeature;
    std::int32_t code;
    if constexpr (kHistogram == PairHistogram::kPfh)
      code = b1 + 5 * b2 + 25 * b3;
    else
      code = b1 | (11 + b2) << 8 | (22 + b3) << 16;
    code = code | undecided;
    /// A NaN normal makes f1 NaN whichever point is the source.
    code = (near1 | near2 | near3 | !(f1 == f1)) ? kNeedsExactPath : code;
    code = v_norm == 0.0f ? no_feature : code;
    code = f4 == 0.0f ? kNoFeature : code;
    codes[j] = code;
  }
}

template <PairHistogram kHistogram, SourceChoice kChoice>
KINSIM_SIMD_CLONES void bin_codes_clone(const PairSource& source, const PairTargets& targets,
                                        std::size_t count, std::int32_t* codes) {
  bin_codes<kHistogram, kChoice>(source, targets, count, codes);
}

}  // namespace

void pair_bin_codes(PairHistogram histogram, const PairSource& source, const PairTargets& targets,
                    std::size_t count, bool source_first_in_pcl, std::int32_t* codes) {
  using H = PairHistogram;
  using C = SourceChoice;
  if (histogram == H::kPfh)
    source_first_in_pcl
        ? bin_codes_clone<H::kPfh, C::kPclFirstKnown>(source, targets, count, codes)
        : bin_codes_clone<H::kPfh, C::kPclFirstUnknown>(source, targets, count, codes);
  else
    source_first_in_pcl
        ? bin_codes_clone<H::kFpfh, C::kPclFirstKnown>(source, targets, count, codes)
        : bin_codes_clone<H::kFpfh, C::kPclFirstUnknown>(source, targets, count, codes);
}

void settle_special_codes(PairHistogram histogram, const PairSource& source,
                          const PairTargets& targets, std::size_t target_count,
                          const std::uint32_t* which, std::size_t count, std::int32_t* codes) {
  thread_local std::vector<std::uint32_t> undecided;
  thread_local std::vector<float> buffer;
  thread_local std::vector<std::int32_t> second;
  undecided.resize(count);
  std::size_t m = 0;
  for (std::size_t k = 0; k < count; ++k) {
    undecided[m] = which[k];
    m += (std::uint32_t(codes[which[k]]) >> 24) == 1;  /// kUndecided set
  }
  if (m == 0) return;
  const auto second_frame = [&](const PairTargets& t, std::size_t n) {
    second.resize(n);
    if (histogram == PairHistogram::kPfh)
      bin_codes_clone<PairHistogram::kPfh, SourceChoice::kSecond>(source, t, n, second.data());
    else
      bin_codes_clone<PairHistogram::kFpfh, SourceChoice::kSecond>(source, t, n, second.data());
  };
  const auto settle = [&](std::size_t k, std::int32_t other) {
    std::int32_t& code = codes[undecided[k]];
    const std::int32_t first = code == kUndecidedNoFeature ? kNoFeature : code & ~kUndecided;
    code = first == other ? first : kNeedsExactPath;
  };
  /// Many uncertain pairs (a planar patch): the second frame of every target costs less than
  /// gathering them.
  if (4 * m > target_count) {
    second_frame(targets, target_count);
    for (std::size_t k = 0; k < m; ++k) settle(k, second[undecided[k]]);
    return;
  }
  buffer.resize(6 * m);
  const float* from[6] = {targets.x, targets.y, targets.z, targets.nx, targets.ny, targets.nz};
  for (int a = 0; a < 6; ++a)
    for (std::size_t k = 0; k < m; ++k) buffer[a * m + k] = from[a][undecided[k]];
  second_frame(
      {&buffer[0], &buffer[m], &buffer[2 * m], &buffer[3 * m], &buffer[4 * m], &buffer[5 * m]}, m);
  for (std::size_t k = 0; k < m; ++k) settle(k, second[k]);
}

bool exact_pair_bins(const Eigen::Vector3f& p1, const Eigen::Vector3f& n1,
                     const Eigen::Vector3f& p2, const Eigen::Vector3f& n2, int subdivisions,
                     int bins[3]) {
  float f1, f2, f3, f4;
  if (!pair_features(p1, n1, p2, n2, f1, f2, f3, f4)) return false;
  bins[0] = angle_bin(f1, subdivisions);
  bins[1] = cosine_bin(f2, subdivisions);
  bins[2] = cosine_bin(f3, subdivisions);
  return true;
}

}  // namespace kinsim::core::detail
