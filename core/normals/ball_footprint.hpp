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

/// Rows row0 .. row0 + count − 1 of a footprint, row k spanning columns [first[k], last[k]]
/// (empty when last[k] < first[k]); the arrays may be longer than count.
struct BallRows {
  int row0 = 0;
  int count = 0;
  std::vector<int> first, last;
};

class BallFootprint {
 public:
  /// `grid_error_px`: the largest |pixel − projection| of any valid point under `intrinsics`
  /// (max_reprojection_error); infinite error means no bound, and every footprint is the frame.
  BallFootprint(const Intrinsics& intrinsics, double grid_error_px, int width, int height);

  /// The rows and columns, clipped to the frame, that may hold a point within `radius` of `q`
  /// (finite); no other pixel does.
  void rows(const Eigen::Vector3f& q, float radius, BallRows& out) const;
  /// The same for a ball given in double precision (e.g. one enclosing two queries' balls).
  void rows(const Eigen::Vector3d& centre, double radius, BallRows& out) const;

 private:
  Intrinsics k_;
  double error_;
  int width_, height_;
};

}  // namespace kinsim::core
