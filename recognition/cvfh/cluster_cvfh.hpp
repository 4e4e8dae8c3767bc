#pragma once
/// The CVFH signatures of one segmented cluster of an organized frame (KTH §5.2): normals of
/// the cluster's points alone, then the core's CVFH, one signature per smooth region.

#include <cstdint>
#include <vector>

#include "core/cloud/organized_cloud.hpp"
#include "core/features/vfh.hpp"

namespace kinsim::recognition {

struct ClusterCvfhOptions {
  /// m: radius of the normals the regions and signatures use. 2 cm spans 4-6 pixels of a QVGA
  /// Kinect at 1-1.5 m, enough points for a plane fit through its noise.
  float normal_radius = 0.02f;
  /// m: the cluster is thinned to one point per voxel of this edge before CVFH (normals come
  /// from all its points first), as PCL's CVFH pipelines voxel-grid their clouds: the density,
  /// and with it the regions' growth, is then the same at any distance. 5 mm is the leaf
  /// CVFHEstimation's defaults assume; 0: no thinning.
  float leaf_size = 0.005f;
  /// The core's CVFH. Corrected mode: f2 and f3 use all their bins (docs/descriptors.md).
  /// Bins in percent: a cluster cut by occlusion or by the table has fewer points than the
  /// training view it matches, which raw counts would count against it.
  core::CvfhOptions cvfh = [] {
    core::CvfhOptions o;
    o.mode = core::VfhMode::kCorrected;
    o.normalize_bins = true;
    o.min_points = 30;
    return o;
  }();
  int threads = 0;  ///< 0: all cores; results do not depend on it
};

/// Signatures of the cluster frame.points[indices] (pixel indices); empty when it has fewer
/// than 3 points. Neighbours come from the cluster only, so the table under an object does
/// not bend its normals.
std::vector<core::VfhSignature> cluster_cvfh(const core::OrganizedCloud& frame,
                                             const std::vector<std::uint32_t>& indices,
                                             const ClusterCvfhOptions& options = {});

}  // namespace kinsim::recognition
