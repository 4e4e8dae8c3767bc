#pragma once
/// Radius search on an organized frame without a tree: the r-ball around a point projects into
/// a pixel window whose half-size follows from the focal length, r and the point's depth, so
/// scanning that window and testing distances finds exactly the points within r.

#include "core/search/radius_search.hpp"

namespace kinsim::core {

/// Inclusive pixel bounds of the window a radius search scans.
struct PixelWindow {
  int u0 = 0, u1 = -1, v0 = 0, v1 = -1;
};

class OrganizedWindowSearch final : public RadiusSearch {
 public:
  /// `cloud` must be organized; its intrinsics bound the windows (estimate_intrinsics() gives
  /// them for clouds that do not carry any).
  /// The constructor measures how far the grid strays from those intrinsics (one pass) and
  /// widens every window by that error, so the search stays exact for any organized cloud:
  /// wrong intrinsics only cost speed.
  explicit OrganizedWindowSearch(const OrganizedCloud& cloud);
  void radius_search(std::size_t i, float radius, std::vector<int>& indices,
                     std::vector<float>& sqr_distances) const override;

  /// Largest |pixel − projection| of any valid point under the cloud's intrinsics.
  double grid_error_px() const { return grid_error_px_; }

  /// The pixels that hold every point within `radius` of the valid point `i` (the whole
  /// image where no finite bound exists): callers that scan it themselves find the same
  /// neighbours as radius_search, in row-major order.
  PixelWindow window(std::size_t i, float radius) const;
  const OrganizedCloud& cloud() const { return cloud_; }

 private:
  const OrganizedCloud& cloud_;
  double grid_error_px_ = 0.0;
};

/// Largest distance (pixels, per axis) between a valid point's grid position and its pinhole
/// projection under `intrinsics`; infinity where a valid point has z <= 0.
double max_reprojection_error(const OrganizedCloud& cloud, const Intrinsics& intrinsics);

/// Pinhole intrinsics that reproject the cloud's valid points onto their own pixels (least
/// squares), with the largest reprojection error, so windows can be widened to stay exact.
struct FittedIntrinsics {
  Intrinsics intrinsics;
  double max_error_px = 0.0;
};
FittedIntrinsics estimate_intrinsics(const OrganizedCloud& cloud);

}  // namespace kinsim::core
