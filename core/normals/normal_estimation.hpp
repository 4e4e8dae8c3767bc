#pragma once
/// Surface normals and curvature per point (Bedkowski §3; PCL NormalEstimation semantics).

#include <vector>

#include <Eigen/Core>

#include "core/cloud/organized_cloud.hpp"
#include "core/search/radius_search.hpp"

namespace kinsim::core {

/// Per point: unit normal flipped towards the viewpoint, and curvature λ0/(λ0+λ1+λ2). NaN
/// where the neighbourhood has fewer than 3 points (and for invalid points).
struct NormalCloud {
  std::vector<Eigen::Vector3f> normals;
  std::vector<float> curvature;
  std::size_t size() const { return normals.size(); }
};

enum class NormalMethod {
  kExact,  ///< PCA of every valid point within the radius: PCL NormalEstimation's result
  /// Integral-image window statistics with PCL's depth-change mask, constant time per pixel;
  /// PCA normals and curvature as IntegralImageNormalEstimation's COVARIANCE_MATRIX mode gives.
  kFast,
};

struct NormalOptions {
  /// m (exact method). A point q is a neighbour when the float |p − q|² < float(r·r), r widened
  /// to double first, as PCL's KdTreeFLANN tests it.
  float radius = 0.03f;
  NormalMethod method = NormalMethod::kExact;
  int threads = 0;  ///< 0: all cores; results do not depend on it
  /// Fast method, with PCL IntegralImageNormalEstimation's defaults: a pixel is a depth edge
  /// when its depth jumps by more than factor·(|z| + 1)·2 to the right or below; the window is
  /// normal_smoothing_size pixels square, shrunk near edges, and the image border of that many
  /// pixels gets NaN (BORDER_POLICY_IGNORE).
  float max_depth_change_factor = 0.02f;
  float normal_smoothing_size = 10.0f;
};

/// Normals of an organized cloud (the window search is used for the exact method).
NormalCloud estimate_normals(const OrganizedCloud& cloud, const NormalOptions& options);

/// The fast method alone: PCA (a vectorized double solve) of window statistics from integral
/// images (in double, per band of rows, centred on the band's mean), windows as
/// IntegralImageNormalEstimation picks them. `cloud` must be organized.
NormalCloud estimate_fast_normals(const OrganizedCloud& cloud, const NormalOptions& options);

/// Exact normals over any search (unorganized clouds, PCL's k-search semantics in tests).
NormalCloud estimate_normals(const std::vector<Eigen::Vector3f>& points, const RadiusSearch& search,
                             float radius, const Eigen::Vector3f& viewpoint, int threads = 0);

/// Exact normals of the points `indices` only (PCL's setIndices): entry k of the result belongs
/// to points[indices[k]]; neighbours still come from the whole cloud.
NormalCloud estimate_normals(const std::vector<Eigen::Vector3f>& points, const RadiusSearch& search,
                             float radius, const Eigen::Vector3f& viewpoint,
                             const std::vector<int>& indices, int threads = 0);

}  // namespace kinsim::core
