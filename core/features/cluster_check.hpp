#pragma once
/// The clusters VFH and CVFH describe: at least two points, every index inside the cloud and on
/// a finite point. PCL takes NaN points too and bins their NaN features into bin 0; a cluster
/// with such points is a caller's mistake, so it is refused here.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace kinsim::core::detail {

inline void check_cluster(const std::vector<Eigen::Vector3f>& points,
                          const std::vector<Eigen::Vector3f>& normals,
                          const std::vector<int>& indices) {
  if (normals.size() != points.size())
    throw std::invalid_argument("cluster descriptor: " + std::to_string(normals.size()) +
                                " normals for " + std::to_string(points.size()) + " points");
  if (indices.size() < 2)
    throw std::invalid_argument("cluster descriptor: the cluster has " +
                                std::to_string(indices.size()) + " points; at least 2 needed");
  for (const int i : indices) {
    if (i < 0 || std::size_t(i) >= points.size())
      throw std::invalid_argument("cluster descriptor: index " + std::to_string(i) +
                                  " outside the cloud of " + std::to_string(points.size()) +
                                  " points");
    if (!points[i].allFinite())
      throw std::invalid_argument("cluster descriptor: point " + std::to_string(i) +
                                  " is not a valid (finite) point");
  }
}

}  // namespace kinsim::core::detail
