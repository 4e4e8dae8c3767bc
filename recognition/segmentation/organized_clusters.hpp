#pragma once
/// Euclidean clusters of an organized frame found through its pixel grid: the same clusters as a
/// kd-tree's (points link when nearer than the tolerance, clusters are the connected components
/// of those links), with each point's neighbours looked up in an image window that provably
/// holds every point within the tolerance. At VGA it is many times faster than PCL's
/// EuclideanClusterExtraction on a kd-tree, which segmentation.cpp keeps for unorganized clouds.

#include <cstdint>
#include <vector>

#include "core/cloud/organized_cloud.hpp"

namespace kinsim::recognition {

/// Clusters of frame.points[pixels] (valid pixel indices of an organized frame): points nearer
/// than `tolerance` m (squared distances compared in float, as PCL's kd-tree does) belong to one
/// cluster; clusters with fewer than `min_size` or more than `max_size` points are dropped. Each
/// cluster's pixels ascend; clusters come in the order of their first pixel.
std::vector<std::vector<std::uint32_t>> organized_euclidean_clusters(
    const core::OrganizedCloud& frame, const std::vector<std::uint32_t>& pixels, double tolerance,
    int min_size, int max_size);

}  // namespace kinsim::recognition
