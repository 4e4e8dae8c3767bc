/// The batch solver of smallest_eigenpairs.hpp. Every step is +, −, ×, ÷, √, min, max or a
/// select, so GCC vectorizes the loop and every clone (and the scalar remainder) rounds alike.
/// The two transcendental functions are truncated series on ranges small enough for double
/// precision: they cost a fraction of libm's calls and vectorize.

#include "core/normals/smallest_eigenpairs.hpp"

#include <cmath>
#include <limits>

#include "common/numbers.hpp"
#include "common/simd.hpp"

namespace kinsim::core {

namespace {

constexpr double kSqrt3 = 1.73205080756887729353;
constexpr double kTanPi12 = 0.26794919243112270647;  ///< tan(π/12) = 2 − √3
constexpr double kTiny = std::numeric_limits<double>::min();

/// By value (std::max returns a reference, which keeps GCC from if-converting the loop).
inline double max_of(double a, double b) {
  return a > b ? a : b;
}
inline double min_of(double a, double b) {
  return a < b ? a : b;
}

/// atan(u) for |u| ≤ tan(π/12): Taylor series to u²³, remainder below 3e-16.
inline double atan_small(double u) {
  const double z = u * u;
  double p = -1.0 / 23;
  p = p * z + 1.0 / 21;
  p = p * z - 1.0 / 19;
  p = p * z + 1.0 / 17;
  p = p * z - 1.0 / 15;
  p = p * z + 1.0 / 13;
  p = p * z - 1.0 / 11;
  p = p * z + 1.0 / 9;
  p = p * z - 1.0 / 7;
  p = p * z + 1.0 / 5;
  p = p * z - 1.0 / 3;
  p = p * z + 1.0;
  return u * p;
}

/// atan2(y, x) for y ≥ 0, in [0, π]: reduced to [0, 1] by symmetry, then by
/// atan(t) = π/6 + atan((√3·t − 1) / (t + √3)) to |u| ≤ tan(π/12).
inline double atan2_upper(double y, double x) {
  const double ax = std::abs(x);
  const double hi = max_of(y, ax), lo = min_of(y, ax);
  const double t = lo / max_of(hi, kTiny);  // 0 when both are 0
  const bool reduce = t > kTanPi12;
  const double shifted = (t * kSqrt3 - 1.0) / (t + kSqrt3);
  double a = atan_small(reduce ? shifted : t) + (reduce ? kPi / 6 : 0.0);
  a = y > ax ? kPi / 2 - a : a;
  return x < 0 ? kPi - a : a;
}

/// cos(t) for 0 ≤ t ≤ π/3: Taylor series to t¹⁸, remainder below 2e-18.
inline double cos_small(double t) {
  const double z = t * t;
  double p = 1.0 / 6402373705728000.0;  // 1/18!
  p = p * z - 1.0 / 20922789888000.0;   // 1/16!
  p = p * z + 1.0 / 87178291200.0;      // 1/14!
  p = p * z - 1.0 / 479001600.0;        // 1/12!
  p = p * z + 1.0 / 3628800.0;          // 1/10!
  p = p * z - 1.0 / 40320.0;            // 1/8!
  p = p * z + 1.0 / 720.0;              // 1/6!
  p = p * z - 1.0 / 24.0;
  p = p * z + 1.0 / 2.0;
  return 1.0 - z * p;
}

KINSIM_SIMD_CLONES
void solve(const double* __restrict xx, const double* __restrict xy, const double* __restrict xz,
           const double* __restrict yy, const double* __restrict yz, const double* __restrict zz,
           std::size_t count, float* __restrict nx, float* __restrict ny, float* __restrict nz,
           float* __restrict curvature) {
  for (std::size_t i = 0; i < count; ++i) {
    /// Scaled by the largest coefficient, as eigen33: the cubic's coefficients stay near 1.
    /// No select before a division: GCC would not speculate it, and the loop would not vectorize.
    const double scale = max_of(
        max_of(max_of(std::abs(xx[i]), std::abs(xy[i])), max_of(std::abs(xz[i]), std::abs(yy[i]))),
        max_of(max_of(std::abs(yz[i]), std::abs(zz[i])), kTiny));
    const double inv = 1.0 / scale;
    const double a00 = xx[i] * inv, a01 = xy[i] * inv, a02 = xz[i] * inv;
    const double a11 = yy[i] * inv, a12 = yz[i] * inv, a22 = zz[i] * inv;

    /// Characteristic polynomial λ³ − c2·λ² + c1·λ − c0.
    const double c0 = a00 * a11 * a22 + 2.0 * a01 * a02 * a12 - a00 * a12 * a12 - a11 * a02 * a02 -
                      a22 * a01 * a01;
    const double c1 = a00 * a11 - a01 * a01 + a00 * a22 - a02 * a02 + a11 * a22 - a12 * a12;
    const double c2 = a00 + a11 + a22;
    const double c2_over_3 = c2 * (1.0 / 3.0);
    const double a_over_3 = min_of((c1 - c2 * c2_over_3) * (1.0 / 3.0), 0.0);
    const double half_b = 0.5 * (c0 + c2_over_3 * (2.0 * c2_over_3 * c2_over_3 - c1));
    const double q = min_of(half_b * half_b + a_over_3 * a_over_3 * a_over_3, 0.0);
    const double rho = std::sqrt(-a_over_3);
    /// Of the three trigonometric roots c2/3 + 2ρ·cos((φ + 2πk)/3), φ = atan2(√−q, b/2), the
    /// smallest is c2/3 − 2ρ·cos((π − φ)/3); π − φ = atan2(√−q, −b/2) lies in [0, π].
    const double psi = atan2_upper(std::sqrt(-q), -half_b);
    /// A covariance is positive semi-definite: a negative root is rounding.
    const double lambda = max_of(c2_over_3 - 2.0 * rho * cos_small(psi * (1.0 / 3.0)), 0.0);

    /// The eigenvector is orthogonal to the rows of A − λ0·I: the longest of their cross
    /// products is the best conditioned.
    const double r00 = a00 - lambda, r11 = a11 - lambda, r22 = a22 - lambda;
    const double u0 = a01 * a12 - a02 * r11, u1 = a02 * a01 - r00 * a12,
                 u2 = r00 * r11 - a01 * a01;  // row 0 × row 1
    const double v0 = a01 * r22 - a02 * a12, v1 = a02 * a02 - r00 * r22,
                 v2 = r00 * a12 - a01 * a02;  // row 0 × row 2
    const double w0 = r11 * r22 - a12 * a12, w1 = a12 * a02 - a01 * r22,
                 w2 = a01 * a12 - r11 * a02;  // row 1 × row 2
    const double lu = u0 * u0 + u1 * u1 + u2 * u2;
    const double lv = v0 * v0 + v1 * v1 + v2 * v2;
    const double lw = w0 * w0 + w1 * w1 + w2 * w2;
    /// Selects, not branches (& rather than &&), so that the loop vectorizes.
    const bool pick_u = (lu >= lv) & (lu >= lw);
    const bool pick_v = lv >= lw;
    const double f0 = pick_v ? v0 : w0, f1 = pick_v ? v1 : w1, f2 = pick_v ? v2 : w2;
    const double lf = pick_v ? lv : lw;
    const double e0 = pick_u ? u0 : f0, e1 = pick_u ? u1 : f1, e2 = pick_u ? u2 : f2;
    const double length = std::sqrt(pick_u ? lu : lf);
    /// Where every cross product vanishes, 0·∞: NaN, as eigen33's 0/0.
    const double inv_length = 1.0 / length;
    nx[i] = float(e0 * inv_length);
    ny[i] = float(e1 * inv_length);
    nz[i] = float(e2 * inv_length);
    curvature[i] = float(lambda / max_of(c2, kTiny));  // 0 for the zero matrix
  }
}

}  // namespace

void smallest_eigenpairs(const SymmetricMatrices& in, std::size_t count, const Eigenpairs& out) {
  solve(in.xx, in.xy, in.xz, in.yy, in.yz, in.zz, count, out.nx, out.ny, out.nz, out.curvature);
}

}  // namespace kinsim::core
