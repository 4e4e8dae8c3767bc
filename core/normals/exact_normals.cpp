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

/// Exact normals of an organized frame. Rows of query points are spread over the threads;
/// within a row the footprints of neighbouring points overlap almost entirely, so the rows they
/// scan stay in cache.
NormalCloud organized_exact_normals(const OrganizedCloud& cloud, float radius, int threads) {
  NormalCloud out;
  out.normals.assign(cloud.size(), Eigen::Vector3f::Constant(kNaN));
  out.curvature.assign(cloud.size(), kNaN);
  const CoordinateGrid grid(cloud);
  const BallFootprint footprint(cloud.intrinsics, max_reprojection_error(cloud, cloud.intrinsics),
                                cloud.width, cloud.height);
  parallel_for_chunks(std::size_t(cloud.height), threads, 4, [&](std::size_t v0, std::size_t v1) {
    std::vector<RowSpan> spans;
    for (std::size_t i = v0 * cloud.width; i < v1 * cloud.width; ++i) {
      const Eigen::Vector3f& p = cloud.points[i];
      if (!p.allFinite()) continue;
      const int row0 = footprint.rows(p, radius, spans);
      const BallMoments m = ball_moments(grid, p, radius, row0, spans);
      if (m.count < 3) continue;
      Eigen::Matrix3f covariance;
      covariance_from_sums(m.sums, std::size_t(m.count), covariance);
      plane_from_covariance(covariance, p, cloud.viewpoint, out.normals[i], out.curvature[i]);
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
