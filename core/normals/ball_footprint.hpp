#pragma once
/// Where the r-ball around a point can appear in an organized frame: the image rows it may
/// touch and, per row, the columns. The ball's image under a pinhole camera is an ellipse (the
/// cone of rays that meet the ball cut by the image plane); the footprint is that ellipse,
/// widened by how far the grid strays from the intrinsics, so it holds every pixel whose point
/// lies within r. It is about π/4 of the bounding square the window search scans, and the
/// exact normals test each pixel in it, so a tighter footprint is directly less work.

#include <vector>

#include <Eigen/Core>

#include "core/cloud/organized_cloud.hpp"

namespace kinsim::core {

/// Columns [first, last] of one image row; empty when last < first.
struct RowSpan {
  int first = 0;
  int last = -1;
};

class BallFootprint {
 public:
  /// `grid_error_px`: the largest |pixel − projection| of any valid point under `intrinsics`
  /// (max_reprojection_error); infinite error means no bound, and every footprint is the frame.
  BallFootprint(const Intrinsics& intrinsics, double grid_error_px, int width, int height);

  /// Fills spans[k] with the columns of row row0 + k that may hold a point within `radius` of
  /// `q` (finite), clipped to the frame, and returns row0. Rows outside the returned range hold
  /// no such point.
  int rows(const Eigen::Vector3f& q, float radius, std::vector<RowSpan>& spans) const;

 private:
  Intrinsics k_;
  double error_;
  int width_, height_;
};

}  // namespace kinsim::core
