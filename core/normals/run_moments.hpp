#pragma once
/// The neighbourhood sums of a run of kLanes consecutive pixels of one image row, gathered in
/// one sweep of a pixel window shared by the run: SIMD lane k holds pixel u0 + k, and every
/// window offset (dv, du) tests, for all lanes at once, the pixel at that offset from each lane's
/// own. The hot loop of the exact normals: no per-point footprint, one unaligned load per
/// coordinate for sixteen queries, and the sums come out as lane arrays ready for the batched
/// eigen solve (lane_planes.hpp).

#include <cstddef>
#include <memory>

#include <Eigen/Core>

#include "core/cloud/organized_cloud.hpp"

namespace kinsim::core {

constexpr int kRunLanes = 16;

/// An organized cloud's coordinates as three arrays (structure of arrays), each row padded with
/// kPad NaN columns on both sides, so a window offset that leaves the frame for some lanes reads
/// NaN there (which no distance test accepts) instead of another row's points.
class CoordinatePlanes {
 public:
  static constexpr int kPad = kRunLanes;
  explicit CoordinatePlanes(const OrganizedCloud& cloud);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t stride() const { return stride_; }  ///< floats per padded row
  /// Frame pixel (u, v) is at offset v·stride + kPad + u of each plane.
  const float* x() const { return x_; }
  const float* y() const { return y_; }
  const float* z() const { return z_; }

 private:
  int width_, height_;
  std::size_t stride_;
  std::unique_ptr<float[]> storage_;
  const float *x_, *y_, *z_;
};

/// The pixel window a run sweeps: image rows [row0, row1] and column offsets [du0, du1] from
/// each lane's own column. Empty when row1 < row0.
struct RunWindow {
  int row0 = 0, row1 = -1, du0 = 0, du1 = -1;
};

/// The window holding every neighbour within `radius` of each valid lane of the run at
/// (u0, v), from the intrinsics and the grid's largest reprojection error `grid_error_px`
/// (max_reprojection_error). Lanes whose ball reaches the camera plane have no finite window:
/// they are left out of it and their bits set in `unbounded` (bit k for lane k).
RunWindow run_window(const CoordinatePlanes& planes, const Intrinsics& intrinsics,
                     double grid_error_px, int v, int u0, float radius, unsigned& unbounded);

/// Per lane: the count of neighbours p with float |p − q|² < r² (q the lane's point, tested as
/// PCL's kd-tree tests it) and the sums of d = p − q in PCL's accumulator order (xx xy xz yy yz
/// zz x y z). Each lane adds its neighbours one after another in image order (rows, then
/// columns), so a lane's sums depend only on its neighbour set, never on the window swept, the
/// run, the thread, or which SIMD clone runs.
struct RunMoments {
  alignas(64) float sums[9][kRunLanes];
  alignas(64) int count[kRunLanes];
};

/// Sweeps `window` for the pixels u0 .. u0 + kRunLanes − 1 of row v (columns past the frame's
/// width are NaN queries with no neighbours). The window must hold every neighbour of each lane
/// that is to be used, and offsets are clipped to columns some lane can see.
void run_moments(const CoordinatePlanes& planes, int v, int u0, const RunWindow& window,
                 float radius, RunMoments& out);

}  // namespace kinsim::core
