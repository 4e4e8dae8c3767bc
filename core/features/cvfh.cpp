/// CVFHEstimation::computeFeature without PCL: the low-curvature points of the cluster get
/// fresh normals, smooth regions grow over them, and every region large enough gives one VFH
/// made from its centroid and mean normal.

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/features/cluster_check.hpp"
#include "core/features/flann_search.hpp"
#include "core/features/vfh.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/search/radius_search.hpp"

namespace kinsim::core {

namespace {

/// extractEuclideanClustersSmooth: from each unassigned point in turn, a breadth-first region
/// over neighbours within `tolerance` whose normals make an angle below `max_angle` with the
/// normal of the point that reached them; regions of at least `min_points` are kept, sorted.
///
/// With every neighbour followed, a region is the connected component of that (symmetric)
/// relation and does not depend on the search order. PCL skips the first neighbour of every
/// search (`skip_first`), taking it for the query point; its unsorted kd-tree mostly returns
/// another point first, so PCL drops some links, and the regions depend on the tree's order.
std::vector<std::vector<int>> smooth_regions(const std::vector<Eigen::Vector3f>& normals,
                                             const RadiusSearch& search, float tolerance,
                                             double max_angle, std::size_t min_points,
                                             bool skip_first) {
  const std::size_t n = normals.size();
  std::vector<char> assigned(n, 0);
  std::vector<std::vector<int>> regions;
  std::vector<int> nb;
  std::vector<float> d2;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (assigned[seed]) continue;
    assigned[seed] = 1;
    std::vector<int> region{int(seed)};
    for (std::size_t k = 0; k < region.size(); ++k) {
      const Eigen::Vector3f& from = normals[region[k]];
      search.radius_search(std::size_t(region[k]), tolerance, nb, d2);
      for (std::size_t m = skip_first ? 1 : 0; m < nb.size(); ++m) {
        const int j = nb[m];
        if (assigned[j]) continue;
        /// A NaN normal makes acos NaN: no link, as in PCL.
        const double dot = from.dot(normals[j]);
        if (std::acos(dot) < max_angle) {
          assigned[j] = 1;
          region.push_back(j);
        }
      }
    }
    if (region.size() >= min_points) {
      std::sort(region.begin(), region.end());
      regions.push_back(std::move(region));
    }
  }
  return regions;
}

/// The region's mean point and normalized mean normal, summed as PCL sums them: 4-vectors
/// (points with w = 1, normals with w = 0) in ascending index order.
void region_frame(const std::vector<Eigen::Vector3f>& points,
                  const std::vector<Eigen::Vector3f>& normals, const std::vector<int>& region,
                  Eigen::Vector3f& centroid, Eigen::Vector3f& normal) {
  Eigen::Vector4f avg_normal = Eigen::Vector4f::Zero(), avg_centroid = Eigen::Vector4f::Zero();
  for (const int i : region) {
    avg_normal += Eigen::Vector4f(normals[i].x(), normals[i].y(), normals[i].z(), 0.0f);
    avg_centroid += Eigen::Vector4f(points[i].x(), points[i].y(), points[i].z(), 1.0f);
  }
  avg_normal /= static_cast<float>(region.size());
  avg_centroid /= static_cast<float>(region.size());
  avg_normal.normalize();
  normal = avg_normal.head<3>();
  centroid = avg_centroid.head<3>();
}

/// compute3DCentroid over the finite points of `points[indices]`, float sums in order.
Eigen::Vector3f finite_centroid(const std::vector<Eigen::Vector3f>& points,
                                const std::vector<int>* indices) {
  Eigen::Vector4f sum = Eigen::Vector4f::Zero();
  unsigned count = 0;
  const std::size_t n = indices ? indices->size() : points.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f& p = points[indices ? (*indices)[k] : int(k)];
    if (!p.allFinite()) continue;
    sum[0] += p.x();
    sum[1] += p.y();
    sum[2] += p.z();
    ++count;
  }
  sum /= static_cast<float>(count);
  return sum.head<3>();
}

}  // namespace

CvfhResult compute_cvfh(const std::vector<Eigen::Vector3f>& points,
                        const std::vector<Eigen::Vector3f>& normals,
                        const std::vector<float>& curvature, const std::vector<int>& indices,
                        const CvfhOptions& options) {
  detail::check_cluster(points, normals, indices);
  if (curvature.size() != points.size())
    throw std::invalid_argument("CVFH: " + std::to_string(curvature.size()) + " curvatures for " +
                                std::to_string(points.size()) + " points");
  const bool corrected = options.mode == VfhMode::kCorrected;

  /// Step 0: points that curve more than the threshold join no region (NaN curvature stays).
  std::vector<int> kept;
  for (const int i : indices)
    if (!(curvature[i] > options.curvature_threshold)) kept.push_back(i);
  std::vector<Eigen::Vector3f> kept_points(kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) kept_points[k] = points[kept[k]];

  /// Step 1: normals of the kept points alone, flipped towards the origin (PCL's cloud of them
  /// has a zero sensor origin), and smooth regions over them. PCL searches both with unsorted
  /// kd-trees, whose order the compatible mode reproduces; the corrected mode searches exactly
  /// and follows every link.
  CvfhResult result;
  std::vector<std::vector<int>> regions;
  if (!kept.empty() && kept.size() >= options.min_points) {  // no search over no points
    std::unique_ptr<RadiusSearch> search;
    if (corrected)
      search = std::make_unique<BruteForceSearch>(kept_points);
    else
      search = std::make_unique<FlannOrderSearch>(kept_points);
    const NormalCloud fresh = estimate_normals(kept_points, *search, options.normal_radius,
                                               Eigen::Vector3f::Zero(), options.threads);
    regions = smooth_regions(fresh.normals, *search, options.cluster_tolerance,
                             options.angle_threshold, options.min_points, !corrected);
    for (const std::vector<int>& region : regions) {
      CvfhRegion r;
      region_frame(kept_points, fresh.normals, region, r.centroid, r.normal);
      r.indices.reserve(region.size());
      for (const int k : region) r.indices.push_back(kept[k]);
      result.regions.push_back(std::move(r));
    }
  }

  /// Step 2: one VFH per region over the whole cluster with its given normals, distances
  /// normalized and the size component on.
  VfhOptions vfh;
  vfh.mode = options.mode;
  vfh.viewpoint = corrected ? options.viewpoint : Eigen::Vector3f::Zero();
  vfh.normalize_bins = options.normalize_bins;
  vfh.normalize_distances = true;
  vfh.size_component = true;
  for (const CvfhRegion& r : result.regions) {
    vfh.centroid = r.centroid;
    vfh.normal = r.normal;
    result.signatures.push_back(compute_vfh(points, normals, indices, vfh));
  }
  if (result.regions.empty()) {
    /// No stable region: the whole cluster with its mean normal. PCL centres it on the whole
    /// input cloud, not on the cluster the indices select.
    vfh.centroid = finite_centroid(points, corrected ? &indices : nullptr);
    vfh.normal.reset();
    result.signatures.push_back(compute_vfh(points, normals, indices, vfh));
  }
  return result;
}

}  // namespace kinsim::core
