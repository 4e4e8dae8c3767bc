/// Exact normals: PCA of every valid point within the radius, reproducing PCL NormalEstimation
/// (features/impl/normal_3d.hpp) step for step so the results agree to float rounding.

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/parallel.hpp"
#include "core/normals/covariance.hpp"
#include "core/normals/eigen33.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/search/organized_search.hpp"

namespace kinsim::core {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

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
      float eigenvalue;
      Eigen::Vector3f n;
      smallest_eigenpair(covariance, eigenvalue, n);
      /// PCL's solvePlaneParameters: |λ0| over the trace of the unscaled matrix, 0 for a
      /// zero trace (all neighbours at one position).
      const float trace = covariance(0, 0) + covariance(1, 1) + covariance(2, 2);
      out.curvature[i] = trace != 0 ? std::abs(eigenvalue / trace) : 0.0f;
      /// flipNormalTowardsViewpoint, float overload.
      const float vx = viewpoint.x() - p.x(), vy = viewpoint.y() - p.y(),
                  vz = viewpoint.z() - p.z();
      if (vx * n.x() + vy * n.y() + vz * n.z() < 0) n = -n;
      out.normals[i] = n;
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
  const OrganizedWindowSearch search(cloud);
  return estimate_normals(cloud.points, search, options.radius, cloud.viewpoint, options.threads);
}

}  // namespace kinsim::core
