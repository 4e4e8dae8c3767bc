#include "core/normals/lane_planes.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include "common/simd.hpp"

/// The lane helpers below pass GCC vector types by value; they are always inlined, so no call
/// (and no ABI that could differ between the SIMD clones) is ever made.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace kinsim::core {

namespace {

/// Unit roundoff of float.
constexpr double kU = 0x1p-24;

/// Newton steps on the characteristic cubic from 0: enough to reach double precision for any
/// lane whose eigen gap is wide enough to settle (a slow lane fails the residual test).
constexpr int kNewtonSteps = 12;

/// How far PCL's result may stray from ours, in multiples of the rounding estimates below.
///
/// Sums. PCL adds a lane's n terms in float in order of distance, this scan in image order.
/// Every addition rounds by at most u·|partial sum| (u = 2⁻²⁴); treated as independent and
/// uniform, these give each sum a standard deviation of about u·√n·Σ|t|/3, and the
/// difference of the two orders about 0.5·u·√n·Σ|t|. With |d| ≤ r for every term,
/// Σ|dᵢdⱼ| ≤ n·T and Σ|dᵢ| ≤ n·√T (T the mean squared distance to the query), so a
/// covariance entry Sᵢⱼ/n − mᵢmⱼ differs by σ ≈ 0.5·u·√n·(T + 2·|m|·√T), m the mean offset.
/// The normal moves by the perturbation projected on two eigenvectors (at most √2·σ per
/// projection) over the eigen gap, the curvature by the perturbation of λ0 over the trace.
/// The estimate is one standard deviation of those (kSumSigmas = √2): a lane settled at
/// kPclRoundingTolerance = 1e-5 lies ten of them inside the promised 1e-4. The rigorous worst
/// case of the sums, 2·(n − 1)·u·Σ|t|, is at most 3·√n times the estimate, so a settled lane
/// is within 1e-2 of PCL whatever its rounding does, for any n up to 10⁵.
constexpr double kSumSigmas = 1.4142135623730951;
/// Eigen solve. PCL's float closed form (pcl::eigen33) works on the matrix scaled to a
/// largest entry of 1; its cubic's roots carry an absolute error of a few u each (the
/// trigonometric formula adds O(1) terms), and the cross product of rows inherits it.
constexpr double kSolverRoundoffs = 8.0;

/// Eight lanes of double (eight of float, int): one zmm (or ymm pair) per value; GCC's vector
/// arithmetic rounds each lane as scalar code would, in every clone.
constexpr int kHalf = 8;
using D = double __attribute__((vector_size(kHalf * sizeof(double))));
using F = float __attribute__((vector_size(kHalf * sizeof(float))));
using I = int __attribute__((vector_size(kHalf * sizeof(int))));
using L = long long __attribute__((vector_size(kHalf * sizeof(long long))));

template <typename V, typename T>
__attribute__((always_inline)) inline V load(const T* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/// Lane-wise square root (the loop compiles to one vector instruction).
__attribute__((always_inline)) inline D sqrt_lanes(D v) {
  double t[kHalf];
  std::memcpy(t, &v, sizeof t);
  for (double& x : t) x = std::sqrt(x);
  std::memcpy(&v, t, sizeof v);
  return v;
}

__attribute__((always_inline)) inline D abs_lanes(D v) {
  return v < 0.0 ? -v : v;
}
__attribute__((always_inline)) inline D max_lanes(D a, D b) {
  return a > b ? a : b;
}
__attribute__((always_inline)) inline D to_d(F v) {
  return __builtin_convertvector(v, D);
}

KINSIM_SIMD_CLONES
void solve(const RunMoments& m, const float (&q)[3][kRunLanes], float vx0, float vy0, float vz0,
           LanePlanes& out, int (&settled)[kRunLanes]) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int h = 0; h < kRunLanes; h += kHalf) {
    const I count = load<I>(m.count + h);
    /// PCL's covariance, bit for bit, from (our) sums: each sum divided by n in float, then
    /// the means' products subtracted.
    const F fn = __builtin_convertvector(count > 0 ? count : 1, F);
    F a[9];
    for (int j = 0; j < 9; ++j) a[j] = load<F>(m.sums[j] + h) / fn;
    const F c00 = a[0] - a[6] * a[6], c01 = a[1] - a[6] * a[7], c02 = a[2] - a[6] * a[8];
    const F c11 = a[3] - a[7] * a[7], c12 = a[4] - a[7] * a[8], c22 = a[5] - a[8] * a[8];
    const F trace_f = c00 + c11 + c22;

    /// The smallest eigenpair of the matrix scaled to a largest entry of 1, in double. The
    /// characteristic polynomial f(λ) = p0 − p1·λ + p2·λ² − λ³ is positive, decreasing and
    /// convex on [0, λ0] (f'' = 2·(λ0 + λ1 + λ2) − 6λ > 0 there), so Newton's method from 0
    /// climbs to λ0 without overshooting: no trigonometry, no branches.
    const D d00 = to_d(c00), d01 = to_d(c01), d02 = to_d(c02);
    const D d11 = to_d(c11), d12 = to_d(c12), d22 = to_d(c22);
    const D s = max_lanes(max_lanes(max_lanes(abs_lanes(d00), abs_lanes(d11)), abs_lanes(d22)),
                          max_lanes(max_lanes(abs_lanes(d01), abs_lanes(d02)), abs_lanes(d12)));
    const D inv_s = 1.0 / s;
    const D m00 = d00 * inv_s, m01 = d01 * inv_s, m02 = d02 * inv_s;
    const D m11 = d11 * inv_s, m12 = d12 * inv_s, m22 = d22 * inv_s;
    const D p2 = m00 + m11 + m22;
    const D p1 = m00 * m11 - m01 * m01 + m00 * m22 - m02 * m02 + m11 * m22 - m12 * m12;
    const D p0 = m00 * m11 * m22 + 2.0 * m01 * m02 * m12 - m00 * m12 * m12 - m11 * m02 * m02 -
                 m22 * m01 * m01;
    D l = p0 * 0.0;
    for (int step = 0; step < kNewtonSteps; ++step) {
      const D f = p0 - l * (p1 - l * (p2 - l));
      const D df = -p1 + l * (2.0 * p2 - 3.0 * l);
      l -= f / df;
    }
    /// The other two roots from the deflated quadratic, λ1 in its cancellation-free form.
    const D sum12 = p2 - l, prod12 = p1 - l * sum12;
    const D disc = max_lanes(sum12 * sum12 - 4.0 * prod12, p0 * 0.0);
    const D l1 = 2.0 * prod12 / (sum12 + sqrt_lanes(disc));
    const D gap = l1 - l;

    /// The eigenvector: the longest cross product of two rows of M − λ0·I.
    const D r00 = m00 - l, r11 = m11 - l, r22 = m22 - l;
    const D ax = m01 * m12 - m02 * r11, ay = m02 * m01 - r00 * m12, az = r00 * r11 - m01 * m01;
    const D bx = m01 * r22 - m02 * m12, by = m02 * m02 - r00 * r22, bz = r00 * m12 - m01 * m02;
    const D cx = r11 * r22 - m12 * m12, cy = m12 * m02 - m01 * r22, cz = m01 * m12 - r11 * m02;
    const D na = ax * ax + ay * ay + az * az, nb = bx * bx + by * by + bz * bz,
            nc = cx * cx + cy * cy + cz * cz;
    const L pick_a = (na >= nb) & (na >= nc), pick_b = ~pick_a & (nb >= nc);
    const D ex = pick_a ? ax : pick_b ? bx : cx;
    const D ey = pick_a ? ay : pick_b ? by : cy;
    const D ez = pick_a ? az : pick_b ? bz : cz;
    const D inv_len = 1.0 / sqrt_lanes(pick_a ? na : pick_b ? nb : nc);
    const D nx = ex * inv_len, ny = ey * inv_len, nz = ez * inv_len;
    /// Our own solve's error: the residual of the pair over the gap bounds the vector's angle.
    const D wx = r00 * nx + m01 * ny + m02 * nz, wy = m01 * nx + r11 * ny + m12 * nz,
            wz = m02 * nx + m12 * ny + r22 * nz;
    const D residual = sqrt_lanes(wx * wx + wy * wy + wz * wz);

    /// How far PCL's rounding can move this answer (see kSumSigmas, kSolverRoundoffs): the
    /// matrix perturbation over the gap for the normal, over the trace for the curvature.
    const D dn = __builtin_convertvector(count, D);
    const D t = to_d(a[0]) + to_d(a[3]) + to_d(a[5]);
    const D mean =
        sqrt_lanes(to_d(a[6]) * to_d(a[6]) + to_d(a[7]) * to_d(a[7]) + to_d(a[8]) * to_d(a[8]));
    const D sigma = 0.5 * kU * sqrt_lanes(dn) * (t + 2.0 * mean * sqrt_lanes(t));
    const D e = kSumSigmas * sigma * inv_s + kSolverRoundoffs * kU;  // scaled units
    const D normal_error = (e + residual) / gap;
    const D curvature_error = 2.0 * e * s / to_d(trace_f);

    /// flipNormalTowardsViewpoint in float, as PCL; a dot product within the normal's
    /// uncertainty of 0 could flip either way in PCL.
    F fx = __builtin_convertvector(nx, F), fy = __builtin_convertvector(ny, F),
      fz = __builtin_convertvector(nz, F);
    const F vx = vx0 - load<F>(q[0] + h), vy = vy0 - load<F>(q[1] + h),
            vz = vz0 - load<F>(q[2] + h);
    const F dot = vx * fx + vy * fy + vz * fz;
    const D view = sqrt_lanes(to_d(vx) * to_d(vx) + to_d(vy) * to_d(vy) + to_d(vz) * to_d(vz));
    const I flip = dot < 0.0f;
    fx = flip ? -fx : fx, fy = flip ? -fy : fy, fz = flip ? -fz : fz;
    const D curvature = abs_lanes(l * s / to_d(trace_f));

    /// PCL's solver branches (a determinant below float ε, a non-positive root) are taken
    /// only by near-singular matrices; lanes near them are left to PCL's own arithmetic.
    const L regular =
        (p0 > 64.0 * kU) & (l > 64.0 * kU) & (s > double(std::numeric_limits<float>::min()));
    const L sure = regular & (gap > 0.0) & (normal_error <= kPclRoundingTolerance) &
                   (curvature_error <= kPclRoundingTolerance) &
                   (abs_lanes(to_d(dot)) > 4.0 * normal_error * view);
    const I few = count < 3;
    const I ok = few | __builtin_convertvector(sure, I);
    fx = few ? nan : fx, fy = few ? nan : fy, fz = few ? nan : fz;
    const F fc = few ? nan : __builtin_convertvector(curvature, F);
    std::memcpy(out.nx + h, &fx, sizeof fx);
    std::memcpy(out.ny + h, &fy, sizeof fy);
    std::memcpy(out.nz + h, &fz, sizeof fz);
    std::memcpy(out.curvature + h, &fc, sizeof fc);
    std::memcpy(settled + h, &ok, sizeof ok);
  }
}

}  // namespace

void lane_planes(const RunMoments& moments, const float (&q)[3][kRunLanes],
                 const Eigen::Vector3f& viewpoint, LanePlanes& out) {
  int settled[kRunLanes];
  solve(moments, q, viewpoint.x(), viewpoint.y(), viewpoint.z(), out, settled);
  out.settled = 0;
  for (int k = 0; k < kRunLanes; ++k) out.settled |= unsigned(settled[k] != 0) << k;
}

}  // namespace kinsim::core
