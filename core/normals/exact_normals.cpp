/// Exact normals: PCA of every valid point within the radius, reproducing PCL NormalEstimation
/// (features/impl/normal_3d.hpp) step for step so the results agree to float rounding. On an
/// organized frame the neighbourhood sums come straight from a SIMD sweep of a pixel window
/// shared by a run of points (no neighbour list, no sort); they differ from PCL's sequential
/// float sums only by their order of addition, and where that order could matter the point is
/// recomputed in PCL's order.

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/huge_pages.hpp"
#include "common/parallel.hpp"
#include "core/normals/covariance.hpp"
#include "core/normals/eigen33.hpp"
#include "core/normals/lane_planes.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/normals/run_moments.hpp"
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

/// PCL's computation for one point: its neighbours in PCL's order (distance, then index),
/// their float sums in that order, and PCL's eigen solve.
void pcl_order_normal(const OrganizedCloud& cloud, const OrganizedWindowSearch& search,
                      std::size_t i, float radius, std::vector<int>& indices,
                      std::vector<float>& sqr_distances, NormalCloud& out) {
  search.radius_search(i, radius, indices, sqr_distances);
  if (indices.size() < 3) return;
  Eigen::Matrix3f covariance;
  neighbourhood_covariance(cloud.points, indices.data(), indices.size(), covariance);
  plane_from_covariance(covariance, cloud.points[i], cloud.viewpoint, out.normals[i],
                        out.curvature[i]);
}

/// Exact normals of an organized frame, run by run (kRunLanes pixels of a row): one window
/// sweep gives every lane's sums, one batched solve its plane and how far PCL's rounding could
/// move it; the few lanes where that could exceed kPclRoundingTolerance (near-degenerate
/// neighbourhoods, normals seen edge-on) are recomputed in PCL's order and precision. Rows are
/// spread over the threads; every point's result depends on its neighbourhood alone.
NormalCloud organized_exact_normals(const OrganizedCloud& cloud, float radius, int threads) {
  /// Frame-sized results in huge pages: fresh 4 KB pages fault one by one on first touch.
  NormalCloud out;
  out.normals = huge_page_vector<Eigen::Vector3f>(cloud.size());
  std::fill(out.normals.begin(), out.normals.end(), Eigen::Vector3f::Constant(kNaN));
  out.curvature = huge_page_vector<float>(cloud.size());
  std::fill(out.curvature.begin(), out.curvature.end(), kNaN);
  const CoordinatePlanes planes(cloud);
  const OrganizedWindowSearch search(cloud);
  const std::size_t stride = planes.stride();
  parallel_for_chunks(std::size_t(cloud.height), threads, 4, [&](std::size_t v0, std::size_t v1) {
    RunMoments moments;
    LanePlanes fit;
    float q[3][kRunLanes];
    std::vector<int> indices;
    std::vector<float> sqr_distances;
    for (std::size_t v = v0; v < v1; ++v) {
      for (int u0 = 0; u0 < cloud.width; u0 += kRunLanes) {
        unsigned unbounded = 0;
        const RunWindow window = run_window(planes, cloud.intrinsics, search.grid_error_px(),
                                            int(v), u0, radius, unbounded);
        run_moments(planes, int(v), u0, window, radius, moments);
        const std::size_t at = v * stride + CoordinatePlanes::kPad + std::size_t(u0);
        for (int k = 0; k < kRunLanes; ++k)
          q[0][k] = planes.x()[at + k], q[1][k] = planes.y()[at + k], q[2][k] = planes.z()[at + k];
        lane_planes(moments, q, cloud.viewpoint, fit);
        const unsigned settled = fit.settled & ~unbounded;
        const int lanes = std::min(kRunLanes, cloud.width - u0);
        for (int k = 0; k < lanes; ++k) {
          const std::size_t i = v * std::size_t(cloud.width) + std::size_t(u0 + k);
          if (settled >> k & 1u) {
            out.normals[i] = Eigen::Vector3f(fit.nx[k], fit.ny[k], fit.nz[k]);
            out.curvature[i] = fit.curvature[k];
          } else if (cloud.points[i].allFinite()) {
            pcl_order_normal(cloud, search, i, radius, indices, sqr_distances, out);
          }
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
