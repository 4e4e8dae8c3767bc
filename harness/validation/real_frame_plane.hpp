#pragma once
/// The dominant plane of a real organized depth frame: a seeded RANSAC with an inlier band that
/// follows the Kinect's quantization step at each point's depth, a least-squares refinement on
/// the inliers, and the plane's pixel mask (inliers, isolated specks dropped).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/cloud/organized_cloud.hpp"

namespace kinsim::harness {

/// normal . p + offset = 0, unit normal facing the sensor origin (offset >= 0).
struct PlaneFit {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0;
  int inliers = 0;
  double distance(const Eigen::Vector3f& p) const { return normal.dot(p.cast<double>()) + offset; }
};

struct PlaneFitOptions {
  std::uint64_t seed = 1;
  int iterations = 400;
  /// Inlier band: factor x max(min_step, 2.85e-3 z^2) (Khoshelham & Elberink 2012's depth
  /// resolution), a few quantization steps at the point's depth.
  double threshold_factor = 3.0;
  double min_step = 0.003;
  /// A mask pixel is kept when at least this many of its 8 neighbours are in the mask.
  int min_neighbours = 3;
};

/// The inlier band half-width at depth z (m).
double plane_inlier_threshold(double z, const PlaneFitOptions& options);

/// Total least squares plane through `points[indices]` (the smallest principal axis of their
/// covariance); the normal faces the origin.
PlaneFit fit_plane_least_squares(const std::vector<Eigen::Vector3f>& points,
                                 const std::vector<int>& indices);

/// Valid points within the depth-dependent inlier band of `plane`, in index order.
std::vector<int> plane_inliers(const std::vector<Eigen::Vector3f>& points, const PlaneFit& plane,
                               const PlaneFitOptions& options);

/// Seeded RANSAC over the valid points: the plane through three of them with the most inliers
/// (scored on a fixed subsample). Deterministic for a seed.
PlaneFit ransac_plane(const std::vector<Eigen::Vector3f>& points, const PlaneFitOptions& options);

/// Clears mask pixels with fewer than `min_neighbours` of their 8 neighbours set.
void drop_isolated_pixels(std::vector<std::uint8_t>& mask, int width, int height,
                          int min_neighbours);

/// The dominant plane and its pixel mask (1 = on the plane).
struct FramePlane {
  PlaneFit plane;
  std::vector<std::uint8_t> mask;
  int mask_pixels = 0;
};

/// RANSAC, two least-squares refinements on the inliers, then the mask.
FramePlane fit_dominant_plane(const core::OrganizedCloud& cloud, const PlaneFitOptions& options);

}  // namespace kinsim::harness
