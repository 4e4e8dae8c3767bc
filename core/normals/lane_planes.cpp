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

/// Newton steps on the characteristic cubic from 0. The first lands within about a relative
/// λ0 / λ1 of the root and convergence is quadratic from there, so nine settle as many lanes
/// of the test frames as twelve do; a slower lane keeps a residual |(M − λI)·n| ≥ |λ0 − λ|,
/// which enters both error estimates (and unsettles it).
constexpr int kNewtonSteps = 9;

/// How far PCL's result may stray from ours. Both start from the same float terms
/// t = fl(dᵢ·dⱼ) (d = p − q, the query being PCL's first, zero-distance neighbour); they differ
/// in (a) the order the n terms are summed and (b) PCL's float eigen solve. In units of the
/// matrix scaled to a largest entry of 1 (s), with eigenvalues λ0 ≤ λ1 ≤ λ2, g1 = λ1 − λ0 and
/// g2 = λ2 − λ0:
///
/// (a) Sums. Each float addition rounds by at most u·|partial sum| (u = 2⁻²⁴); a sum of
/// dᵢ·dⱼ has partial sums of at most Σ|dᵢdⱼ| ≤ n·wᵢ·wⱼ (Cauchy–Schwarz, wᵢ² = mean dᵢ²), and
/// with roundings of random sign the sum's error grows as √n, not n. The division by n, the
/// means' products and the subtraction add a few roundings of the same size, and the means'
/// sums Σdᵢ (partial sums ≤ n·wᵢ) enter through mᵢmⱼ with |mⱼ| ≤ wⱼ. So the covariance
/// perturbation E has |Eᵢⱼ| ≈ u·(√n + 2)·wᵢ·wⱼ, for PCL's order and ours alike. The normal moves
/// by the part of E·e0 orthogonal to e0 over the gap: |δn| ≤ |E·e0| / g1, and
/// |E·e0| ≤ u·(√n + 2)·|w|·Σⱼ wⱼ|e0ⱼ| — small where the neighbourhood is thin along the
/// camera axes the normal leans on, which is why the scan's sums settle most lanes.
/// (b) Solve. pcl::eigen33 forms the characteristic cubic p(λ) = c0 − c1·λ + c2·λ² − λ³ in
/// float: c0 (the determinant, five triple products) with an error of a few u·A0, A0 the sum
/// of its terms' magnitudes, c1 with a few u·A1. A root moves by the coefficients' errors over
/// the slope p'(λ0) = g1·g2: δλ0 ≈ u·(A0 + λ0·A1) / (g1·g2), and the eigenvector (the
/// cofactors of M − λ0·I) by δλ0 / g1, plus a few u / g1 for the rounding of M's entries and
/// of the cross products. The 1 / (g1²·g2) growth is what the float solve costs PCL on thin,
/// elongated neighbourhoods (object edges, depth steps): there PCL's answer strays from the
/// true eigenvector by far more than the sums' order, and only PCL's own arithmetic (the
/// recompute) reproduces it. Where the determinant is within its error of float ε, or λ0
/// within twice its error of 0, PCL may take its λ0 = 0 branch: the root's error then
/// includes λ0 itself, which moves the normal by λ0 / g1 and the curvature by λ0·s / trace.
///
/// Both terms are estimates of the size of the rounding, not worst cases: measured against
/// PCL on noisy rendered frames (default, tabletop) and the real table and office frames at
/// r = 1, 2, 3, 5 cm, PCL's actual difference stayed below 3 times the estimate for every
/// point (median 0.02-0.15 times). A lane is settled when the estimate is at most
/// kPclRoundingTolerance = 3e-5, so every settled lane measured lies within 1e-4 of PCL. The
/// rigorous worst case of the sums (every rounding of one sign, n·u instead of √n·u) is at
/// most √n times the estimate, and the first-order root bound above takes the sum of the
/// terms' magnitudes already: a settled lane is within 1e-2 of PCL for n up to 10⁵.
constexpr double kSumRoundings = 2.0;    ///< the division, product and subtraction
constexpr double kEntryRoundoffs = 4.0;  ///< M's entries and the cross products, per 1 / g1
/// The determinant's roundings (two per triple product, four additions), and float ε, below
/// which pcl::eigen33 takes the determinant for 0.
constexpr double kDeterminantRoundoffs = 6.0;
constexpr double kFloatEpsilon = 0x1p-23;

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

    /// How far PCL's rounding can move this answer (see kPclRoundingTolerance's derivation).
    const D dn = __builtin_convertvector(count, D);
    /// RMS offsets along the camera axes (scaled units).
    const D ox = sqrt_lanes(to_d(a[0]) * inv_s), oy = sqrt_lanes(to_d(a[3]) * inv_s),
            oz = sqrt_lanes(to_d(a[5]) * inv_s);
    const D spread = sqrt_lanes(ox * ox + oy * oy + oz * oz);
    const D lean = ox * abs_lanes(nx) + oy * abs_lanes(ny) + oz * abs_lanes(nz);
    const D sums = kU * (sqrt_lanes(dn) + kSumRoundings) * spread;
    const D l2 = sum12 - l1;
    const D g2 = l2 - l;
    const D a0 = abs_lanes(m00 * m11 * m22) + 2.0 * abs_lanes(m01 * m02 * m12) +
                 abs_lanes(m00) * m12 * m12 + abs_lanes(m11) * m02 * m02 +
                 abs_lanes(m22) * m01 * m01;
    const D a1 = abs_lanes(m00 * m11) + m01 * m01 + abs_lanes(m00 * m22) + m02 * m02 +
                 abs_lanes(m11 * m22) + m12 * m12;
    /// PCL takes λ0 = 0 where its determinant is below float ε or its root is not positive;
    /// near either branch it may or may not, so its root may be 0 instead of λ0.
    const D root_trig = kU * (a0 + l * a1) / (gap * g2);
    const L near_branch = (p0 <= kFloatEpsilon + kDeterminantRoundoffs * kU * a0) |
                          (l <= 2.0 * root_trig + kEntryRoundoffs * kU);
    const D root = near_branch ? root_trig + l : root_trig;
    const D normal_error = (sums * lean + root + kEntryRoundoffs * kU + residual) / gap;
    const D curvature_error = (2.0 * (sums * spread + root) + residual) * s / to_d(trace_f);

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

    /// PCL's solver branches are in the root's error above; a matrix of denormal entries
    /// (PCL then does not scale it) is left to PCL's own arithmetic.
    const L regular = s > double(std::numeric_limits<float>::min());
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
