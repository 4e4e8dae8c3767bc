#include "recognition/cvfh/cluster_cvfh.hpp"

#include <cmath>
#include <limits>
#include <unordered_set>

#include "core/normals/normal_estimation.hpp"
#include "core/search/organized_search.hpp"

namespace kinsim::recognition {

std::vector<core::VfhSignature> cluster_cvfh(const core::OrganizedCloud& frame,
                                             const std::vector<std::uint32_t>& indices,
                                             const ClusterCvfhOptions& options) {
  if (indices.size() < 3) return {};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  core::OrganizedCloud cluster;
  cluster.width = frame.width, cluster.height = frame.height;
  cluster.intrinsics = frame.intrinsics;
  cluster.viewpoint = frame.viewpoint;
  cluster.points.assign(frame.size(), Eigen::Vector3f::Constant(nan));
  std::vector<int> ids;
  ids.reserve(indices.size());
  for (const std::uint32_t i : indices) {
    cluster.points[i] = frame.points[i];
    ids.push_back(int(i));
  }
  const core::OrganizedWindowSearch search(cluster);
  const core::NormalCloud found = core::estimate_normals(
      cluster.points, search, options.normal_radius, frame.viewpoint, ids, options.threads);
  std::vector<Eigen::Vector3f> normals(frame.size(), Eigen::Vector3f::Constant(nan));
  std::vector<float> curvature(frame.size(), nan);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    normals[std::size_t(ids[k])] = found.normals[k];
    curvature[std::size_t(ids[k])] = found.curvature[k];
  }
  if (options.leaf_size > 0) {
    // The first point (in pixel order) of each occupied voxel stands for it.
    std::unordered_set<std::uint64_t> occupied;
    std::vector<int> kept;
    const float inv = 1.0f / options.leaf_size;
    for (const int i : ids) {
      const Eigen::Vector3f& p = cluster.points[std::size_t(i)];
      if (!normals[std::size_t(i)].allFinite()) continue;
      const auto cell = [&](float x) {
        return std::uint64_t(std::int64_t(std::floor(x * inv)) & 0x1fffff);
      };
      const std::uint64_t key = cell(p.x()) | cell(p.y()) << 21 | cell(p.z()) << 42;
      if (occupied.insert(key).second) kept.push_back(i);
    }
    ids = std::move(kept);
    if (ids.size() < 3) return {};
  }
  core::CvfhOptions cvfh = options.cvfh;
  cvfh.threads = options.threads;
  cvfh.viewpoint = frame.viewpoint;
  return core::compute_cvfh(cluster.points, normals, curvature, ids, cvfh).signatures;
}

}  // namespace kinsim::recognition
