#pragma once
/// Depth-adaptive smoothing of an object's points along their lines of sight, before normals:
/// the Kinect's error lies along the ray (axial sigma_z(z) = 0.0012 + 0.0019 (z - 0.4)^2 m,
/// Nguyen et al. 2012, on top of 1/8-px disparity steps of 2.85e-3 z^2 m, Khoshelham & Elberink
/// 2012; docs/noise-model.md), several cm at 3.5 m, so normals over raw far
/// points follow the noise. Each point keeps its ray and takes a bilateral mean of the ranges
/// of the points seen within a fixed angle of it, weighted by a Gaussian in range difference
/// whose width follows that noise: the noise averages out, a depth step (much larger than the
/// noise) stays. Noise-free views go through the same filter, so database and queries are
/// processed alike.

#include <vector>

#include <Eigen/Core>

namespace kinsim::recognition {

/// m: the Kinect's axial noise plus one disparity step at depth z, the width of the range
/// kernel per `sigmas`.
float kinect_range_noise(float z);

/// The smoothed points, in input order; `points` in the sensor's optical frame (z forward) with
/// the sensor at `viewpoint`. Neighbours: the points whose image-plane position (x/z, y/z) lies
/// within tan(half_angle) of the point's; range weights exp(-dr^2 / (2 s^2)) with
/// s = sigmas * kinect_range_noise(range). Non-finite points and points behind the sensor stay
/// as they are; half_angle <= 0 returns the input.
std::vector<Eigen::Vector3f> smooth_along_sight(const std::vector<Eigen::Vector3f>& points,
                                                const Eigen::Vector3f& viewpoint, float half_angle,
                                                float sigmas);

}  // namespace kinsim::recognition
