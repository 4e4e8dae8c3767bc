/// VFHEstimation::computeFeature: (centroid, mean normal) paired with every cluster point
/// through pair_features, f1..f3 (and f4 with the size component) binned over 45 bins, then the
/// viewpoint component. The arithmetic is PCL's, on the same Eigen 4-vector types where PCL
/// uses them, so sums, norms and bin edges round as in PCL.

#include <cmath>
#include <limits>

#include "core/features/cluster_check.hpp"
#include "core/features/descriptor_detail.hpp"
#include "core/features/descriptors.hpp"
#include "core/features/vfh.hpp"

namespace kinsim::core {

namespace {

constexpr int kFeatureBins = 45;  ///< f1, f2, f3 and f4 each
constexpr int kViewpointBins = 128;
constexpr int kViewpointStart = 4 * kFeatureBins;

/// compute3DCentroid: float sums in index order, divided by the count; PCL sets w = 1.
Eigen::Vector4f cluster_centroid(const std::vector<Eigen::Vector3f>& points,
                                 const std::vector<int>& indices) {
  Eigen::Vector4f c = Eigen::Vector4f::Zero();
  for (const int i : indices) {
    c[0] += points[i].x();
    c[1] += points[i].y();
    c[2] += points[i].z();
  }
  c /= static_cast<float>(indices.size());
  c[3] = 1.0f;
  return c;
}

/// The mean of the finite normals, not renormalized (PCL's normal centroid).
Eigen::Vector4f mean_normal(const std::vector<Eigen::Vector3f>& normals,
                            const std::vector<int>& indices) {
  Eigen::Vector4f n = Eigen::Vector4f::Zero();
  std::size_t count = 0;
  for (const int i : indices) {
    const Eigen::Vector3f& v = normals[i];
    if (!std::isfinite(v.x()) || !std::isfinite(v.y()) || !std::isfinite(v.z())) continue;
    n.noalias() += Eigen::Vector4f(v.x(), v.y(), v.z(), 0.0f);
    ++count;
  }
  n /= static_cast<float>(count);
  return n;
}

/// getMaxDistance's farthest point from the centroid (the first of equals), w cleared, and its
/// distance as a 4-vector norm: the centroid's w enters it.
double distance_scale(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& indices,
                      const Eigen::Vector4f& centroid) {
  const Eigen::Vector3f pivot = centroid.head<3>();
  float max_distance = std::numeric_limits<float>::lowest();
  int farthest = indices[0];
  for (const int i : indices) {
    const float d = (pivot - points[i]).norm();
    if (d > max_distance) {
      max_distance = d;
      farthest = i;
    }
  }
  const Eigen::Vector4f far(points[farthest].x(), points[farthest].y(), points[farthest].z(), 0.0f);
  return (centroid - far).norm();
}

/// PCL converts ⌊128·α⌋ to size_t: NaN and negative values wrap around to huge values and the
/// clamp puts them into the last bin.
int viewpoint_bin(double alpha) {
  const double f = std::floor(alpha * kViewpointBins);
  if (!(f >= 0.0) || f >= kViewpointBins) return kViewpointBins - 1;
  return static_cast<int>(f);
}

/// pcl_round(float) of f4·100, as the unnormalized size component bins it.
int size_bin_cm(float f4) {
  const float x = f4 * 100;
  const float rounded = x < 0.0f ? std::ceil(x - 0.5f) : std::floor(x + 0.5f);
  return detail::clamp_bin(rounded, kFeatureBins);
}

}  // namespace

std::optional<VfhMode> parse_vfh_mode(const std::string& name) {
  if (name == "pcl-compatible") return VfhMode::kPclCompatible;
  if (name == "corrected") return VfhMode::kCorrected;
  return std::nullopt;
}

VfhSignature compute_vfh(const std::vector<Eigen::Vector3f>& points,
                         const std::vector<Eigen::Vector3f>& normals,
                         const std::vector<int>& indices, const VfhOptions& options) {
  detail::check_cluster(points, normals, indices);
  const bool corrected = options.mode == VfhMode::kCorrected;

  /// A given centroid or normal has w = 0 (setCentroidToUse, setNormalToUse).
  Eigen::Vector4f centroid = options.centroid
                                 ? Eigen::Vector4f(options.centroid->x(), options.centroid->y(),
                                                   options.centroid->z(), 0.0f)
                                 : cluster_centroid(points, indices);
  const Eigen::Vector4f normal =
      options.normal
          ? Eigen::Vector4f(options.normal->x(), options.normal->y(), options.normal->z(), 0.0f)
          : mean_normal(normals, indices);
  if (corrected) centroid[3] = 0.0f;

  const Eigen::Vector4f viewpoint(options.viewpoint.x(), options.viewpoint.y(),
                                  options.viewpoint.z(), 0.0f);
  Eigen::Vector4f view_direction = viewpoint - centroid;
  view_direction.normalize();

  VfhSignature h;
  h.fill(0.0f);

  /// The pair-feature blocks.
  const double scale =
      options.normalize_distances ? distance_scale(points, indices, centroid) : 1.0;
  const float incr = options.normalize_bins ? 100.0f / static_cast<float>(indices.size() - 1) : 1;
  const float size_incr = options.size_component ? incr : 0.0f;
  const Eigen::Vector3f c3 = centroid.head<3>(), n3 = normal.head<3>();
  for (const int i : indices) {
    float f[4];
    if (!pair_features(c3, n3, points[i], normals[i], f[0], f[1], f[2], f[3])) continue;
    h[detail::angle_bin(f[0], kFeatureBins)] += incr;
    for (int k = 1; k < 3; ++k) {
      const int bin = corrected ? detail::cosine_bin(f[k], kFeatureBins)
                                : detail::angle_bin(f[k], kFeatureBins);
      h[k * kFeatureBins + bin] += incr;
    }
    if (size_incr != 0.0f) {
      const int bin = options.normalize_distances
                          ? detail::clamp_bin(kFeatureBins * (f[3] / scale), kFeatureBins)
                          : size_bin_cm(f[3]);
      h[3 * kFeatureBins + bin] += size_incr;
    }
  }

  /// The viewpoint component: the angle of each normal to the viewing direction.
  const float vp_incr =
      options.normalize_bins ? static_cast<float>(100.0 / static_cast<double>(indices.size())) : 1;
  for (const int i : indices) {
    const Eigen::Vector4f n(normals[i].x(), normals[i].y(), normals[i].z(), 0.0f);
    const double alpha = (n.dot(view_direction) + 1.0) * 0.5;
    h[kViewpointStart + viewpoint_bin(alpha)] += vp_incr;
  }
  return h;
}

}  // namespace kinsim::core
