#pragma once
/// Global descriptors of a cluster: VFH (Rusu et al., IROS 2010) and CVFH (Aldoma et al., ICCV
/// workshops 2011), as PCL 1.13's VFHEstimation and CVFHEstimation compute them, plus a
/// corrected mode (docs/descriptors.md).
///
/// Layout of the 308 bins, as PCL's: [0, 45) f1, [45, 90) f2, [90, 135) f3, [135, 180) f4 (the
/// size component, 0 unless enabled), [180, 308) the viewpoint component.
///
/// The two modes differ in exactly these places:
/// - f2 and f3 are cosines in [−1, 1]. PCL (since 1.10.1) bins them with f1's formula
///   ⌊45·(f + π)/(2π)⌋, so they only ever reach bins 15–29 of their 45. Corrected: ⌊45·(f + 1)/2⌋.
/// - PCL's computed centroid is homogeneous (w = 1) and enters two 4-vector norms: the viewpoint
///   direction is normalize(vp − c) with a w of −1 (its xyz is shorter than a unit vector, so the
///   viewpoint component is squeezed towards its middle), and with normalize_distances the
///   distance scale is |c − p_max| with a w of 1 (it is sqrt(d² + 1), not d). Corrected: both
///   in 3D. A given centroid has w = 0 in PCL too, so with one the modes agree there.
/// Everything else is PCL's in both modes: the mean normal is not renormalized, a NaN normal
/// pairs into bin 0 of f1 and f2 and into the last viewpoint bin (PCL's float → integer
/// conversion of NaN), and the first blocks count 100/(N − 1) per point for N points.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace kinsim::core {

using VfhSignature = std::array<float, 308>;

enum class VfhMode {
  kPclCompatible,  ///< PCL 1.13's VFHEstimation bin for bin
  kCorrected,      ///< f2/f3 over [−1, 1], 3D viewpoint direction and distance scale
};

/// Parses "pcl-compatible" or "corrected"; nullopt otherwise.
std::optional<VfhMode> parse_vfh_mode(const std::string& name);

/// VFHEstimation's settings, with its defaults.
struct VfhOptions {
  VfhMode mode = VfhMode::kPclCompatible;
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();  ///< setViewPoint
  bool normalize_bins = true;        ///< bins in percent (100/(N − 1) per point), else counts
  bool normalize_distances = false;  ///< size component over 45 bins of the largest distance
  bool size_component = false;       ///< fill bins [135, 180) with the point distances
  std::optional<Eigen::Vector3f> centroid;  ///< setCentroidToUse; default: the points' mean
  std::optional<Eigen::Vector3f> normal;    ///< setNormalToUse; default: mean finite normal
};

/// The VFH of the cluster points[indices]: pair features of (centroid, mean normal) against each
/// point, and the angle of each normal to the centroid's viewing direction. Throws
/// std::invalid_argument for fewer than 2 indices, an index outside the cloud, or an index of a
/// point that is not finite (PCL would bin its NaN features into bin 0).
VfhSignature compute_vfh(const std::vector<Eigen::Vector3f>& points,
                         const std::vector<Eigen::Vector3f>& normals,
                         const std::vector<int>& indices, const VfhOptions& options = {});

/// CVFHEstimation's settings, with its defaults (leaf size 5 mm: tolerance and normal radius
/// are three leaves).
struct CvfhOptions {
  VfhMode mode = VfhMode::kPclCompatible;
  float cluster_tolerance = 0.015f;   ///< m, neighbours in one smooth region
  float normal_radius = 0.015f;       ///< m, radius of the normals recomputed for the regions
  float curvature_threshold = 0.03f;  ///< points curving more than this join no region
  float angle_threshold = 0.125f;     ///< rad, largest angle between neighbouring normals
  std::size_t min_points = 50;        ///< smallest region (and smallest cloud) to segment
  bool normalize_bins = false;        ///< PCL's CVFH default: raw counts
  /// Corrected mode only: PCL's CVFH never passes its viewpoint on to VFH, which uses (0,0,0).
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  int threads = 0;  ///< for the recomputed normals; results do not depend on it
};

/// A stable region of the cluster and the signature made from it.
struct CvfhRegion {
  Eigen::Vector3f centroid;  ///< mean of the region's points
  Eigen::Vector3f normal;    ///< normalized mean of their recomputed normals
  std::vector<int> indices;  ///< cloud indices of the region's points, in input order
};

struct CvfhResult {
  std::vector<VfhSignature> signatures;  ///< one per region, or one for the whole cluster
  std::vector<CvfhRegion> regions;       ///< empty when no region was stable
};

/// CVFH of the cluster points[indices] (CVFHEstimation::computeFeature): drop points whose
/// `curvature` exceeds the threshold, recompute normals of the rest at normal_radius (flipped
/// towards the origin), grow smooth regions (neighbours within the tolerance whose normals
/// differ by less than the angle threshold), keep regions of at least min_points, and make one
/// VFH per region from its centroid and mean normal, with normalized distances and the size
/// component, over all the cluster's points and their given normals. With no stable region,
/// one VFH of the whole cluster; PCL then takes the centroid of the whole cloud, the corrected
/// mode that of the cluster. PCL's region growing skips the first neighbour of each search of
/// its unsorted kd-tree, so its regions depend on that tree: the compatible mode searches with
/// the same FLANN tree, the corrected mode follows every link (regions are then the connected
/// components). Throws std::invalid_argument as compute_vfh.
CvfhResult compute_cvfh(const std::vector<Eigen::Vector3f>& points,
                        const std::vector<Eigen::Vector3f>& normals,
                        const std::vector<float>& curvature, const std::vector<int>& indices,
                        const CvfhOptions& options = {});

/// Writes signatures as PCL's savePCDFileBinary writes a PointCloud<VFHSignature308> (field
/// "vfh", COUNT 308): unorganized, one row each.
void write_vfh_pcd(const std::string& path, const std::vector<VfhSignature>& signatures);

}  // namespace kinsim::core
