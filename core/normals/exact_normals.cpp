/// Exact normals: PCA of every valid point within the radius, reproducing PCL NormalEstimation
/// (features/impl/normal_3d.hpp) step for step so the results agree to float rounding. On an
/// organized frame the neighbourhood sums come straight from a SIMD scan of each point's ball
/// footprint (no neighbour list, no sort); the sums then differ from PCL's sequential float
/// sums only by their order of addition.

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/parallel.hpp"
#include "core/normals/ball_footprint.hpp"
#include "core/normals/ball_moments.hpp"
#include "core/normals/covariance.hpp"
#include "core/normals/eigen33.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/search/organized_search.hpp"

namespace kinsim::core {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// PCA of a neighbourhood's covariance: the normal flipped towards the viewpoint and the
/// curvature, as NormalEstimation's computePointNormal and flipNormalTowardsViewpoint give them.
void plane_from_covariance(const Eigen::Matrix3f& covariance, const Eigen::Vector3f& p,
                           const Eigen::Vector3f& viewpoint, Eigen::Vector3f& normal,
                           float& curvature) {
  float eigenvalue;
  Eigen::Vector3f n;
  smallest_eigenpair(covariance, eigenvalue, n);
  /// PCL's solvePlaneParameters: |λ0| over the trace of the unscaled matrix, 0 for a zero
  /// trace (all neighbours at one position).
  const float trace = covariance(0, 0) + covariance(1, 1) + covariance(2, 2);
  curvature = trace != 0 ? std::abs(eigenvalue / trace) : 0.0f;
  /// flipNormalTowardsViewpoint, float overload.
  const float vx = viewpoint.x() - p.x(), vy = viewpoint.y() - p.y(), vz = viewpoint.z() - p.z();
  if (vx * n.x() + vy * n.y() + vz * n.z() < 0) n = -n;
  normal = n;
}

/// Neighbouring pixels closer than this fraction of r share one scan: the footprint of the
/// ball around their midpoint that holds both balls is barely larger than either.
constexpr float kPairSpacing = 0.25f;

/// Exact normals of an organized frame. Rows of query points are spread over the threads;
/// within a row, two neighbouring points on one surface are scanned together (the loads, the
/// footprint and the loop shared), which leaves each point's sums unchanged (ball_moments.hpp).
NormalCloud organized_exact_normals(const OrganizedCloud& cloud, float radius, int threads) {
  NormalCloud out;
  out.normals.assign(cloud.size(), Eigen::Vector3f::Constant(kNaN));
  out.curvature.assign(cloud.size(), kNaN);
  const CoordinateGrid grid(cloud);
  const BallFootprint footprint(cloud.intrinsics, max_reprojection_error(cloud, cloud.intrinsics),
                                cloud.width, cloud.height);
  auto finish = [&](std::size_t i, const BallMoments& m) {
    if (m.count < 3) return;
    Eigen::Matrix3f covariance;
    covariance_from_sums(m.sums, std::size_t(m.count), covariance);
    plane_from_covariance(covariance, cloud.points[i], cloud.viewpoint, out.normals[i],
                          out.curvature[i]);
  };
  const float pair_spacing = kPairSpacing * radius;
  parallel_for_chunks(std::size_t(cloud.height), threads, 4, [&](std::size_t v0, std::size_t v1) {
    BallRows rows;
    BallMoments m0, m1;
    for (std::size_t v = v0; v < v1; ++v) {
      const std::size_t end = (v + 1) * cloud.width;
      for (std::size_t i = v * cloud.width; i < end;) {
        const Eigen::Vector3f& p = cloud.points[i];
        if (!p.allFinite()) {
          ++i;
          continue;
        }
        if (i + 1 < end && cloud.points[i + 1].allFinite() &&
            (cloud.points[i + 1] - p).norm() < pair_spacing) {
          const Eigen::Vector3d a = p.cast<double>(), b = cloud.points[i + 1].cast<double>();
          const Eigen::Vector3d mid = 0.5 * (a + b);
          /// 1 µm over the exact enclosing radius absorbs the rounding of the midpoint.
          footprint.rows(mid, double(radius) + (a - mid).norm() + 1e-6, rows);
          ball_moments_pair(grid, p, cloud.points[i + 1], radius, rows, m0, m1);
          finish(i, m0);
          finish(i + 1, m1);
          i += 2;
        } else {
          footprint.rows(p, radius, rows);
          finish(i, ball_moments(grid, p, radius, rows));
          ++i;
        }
      }
    }
  });
  return out;
}

}  // namespace

NormalCloud estimate_normals(const std::vector<Eigen::Vector3f>& points, const RadiusSearch& search,
                             float radius, const Eigen::Vector3f& viewpoint,
                             const std::vector<int>& queries, int threads) {
  NormalCloud out;
  out.normals.assign(queries.size(), Eigen::Vector3f::Constant(kNaN));
  out.curvature.assign(queries.size(), kNaN);
  /// Chunks of 256 points amortise the task overhead; every point is computed alone, so the
  /// result is the same for any thread count.
  parallel_for_chunks(queries.size(), threads, 256, [&](std::size_t begin, std::size_t end) {
    std::vector<int> indices;
    std::vector<float> sqr_distances;
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector3f& p = points[queries[i]];
      if (!p.allFinite()) continue;
      search.radius_search(queries[i], radius, indices, sqr_distances);
      if (indices.size() < 3) continue;
      Eigen::Matrix3f covariance = Eigen::Matrix3f::Zero();
      neighbourhood_covariance(points, indices.data(), indices.size(), covariance);
      plane_from_covariance(covariance, p, viewpoint, out.normals[i], out.curvature[i]);
    }
  });
  return out;
}

NormalCloud estimate_normals(const std::vector<Eigen::Vector3f>& points, const RadiusSearch& search,
                             float radius, const Eigen::Vector3f& viewpoint, int threads) {
  std::vector<int> all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  return estimate_normals(points, search, radius, viewpoint, all, threads);
}

NormalCloud estimate_normals(const OrganizedCloud& cloud, const NormalOptions& options) {
  if (!cloud.organized()) throw std::invalid_argument("estimate_normals: cloud is not organized");
  if (options.method == NormalMethod::kFast) return estimate_fast_normals(cloud, options);
  if (!(options.radius > 0.0f)) throw std::invalid_argument("estimate_normals: radius must be > 0");
  return organized_exact_normals(cloud, options.radius, options.threads);
}

}  // namespace kinsim::core
