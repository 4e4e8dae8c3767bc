#pragma once
/// Motion between two organized frames of a static sensor (Bedkowski §5; KTH §4.1, Algorithm 1):
/// a pixel moves when its depth changes by more than the sensor's noise allows, when its normal
/// turns, or when it appears or vanishes; isolated moving pixels and small regions are noise.

#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "core/cloud/organized_cloud.hpp"
#include "core/motion/depth_change_threshold.hpp"
#include "core/normals/normal_estimation.hpp"

namespace kinsim::core {

/// Flags of a motion mask pixel; the same values as the renderer's ground-truth mask.
struct MotionFlags {
  /// The surface seen now moved here: it came nearer, appeared, or turned.
  static constexpr std::uint8_t kMovedHere = 1;
  /// The surface seen before moved away: the pixel now sees farther, or nothing, or it turned.
  static constexpr std::uint8_t kMovedAway = 2;
};

struct MotionOptions {
  /// A pixel valid in both frames moves when |z_cur - z_prev| > depth(max(z_prev, z_cur)).
  DepthChangeThreshold depth;
  /// ... or when both normals are known and turn by more than this. Bedkowski compares normals
  /// to catch surfaces that slide along themselves: the middle of the default scene's rolling
  /// ball keeps its depth within a disparity step but its normals turn by ~13 deg a frame,
  /// while static surfaces' fast normals over 30-pixel windows turn by 0.9-1.5 deg (median,
  /// 1.5-3.5 m).
  float normal_angle_deg = 8.0f;
  /// ... and by more than this many times the median turn of the static surfaces at the same
  /// depth in the same pair of frames (turn_noise.hpp): a structured-light sensor's correlated
  /// error turns static normals by several degrees far away. 0: the fixed angle alone.
  float turn_median_factor = 3.0f;
  /// Normals whose curvature (λ0 / (λ0 + λ1 + λ2)) exceeds this are not trusted for the turn
  /// test: their window spans an edge or a crease and moves with what is beside it, or the
  /// surface is too noisy at its depth for its normal to mean much. 0: off. 0.04, measured by
  /// `kinsim validate-motion` on seeds 1-5 of the default sequence with `kinect` noise (with
  /// min_neighbours 6 and min_depth_share 0.15 below, the rim restored from changed pixels
  /// only): the worst pair's precision 0.963-0.972 (0.939-0.946 at 0.08, 0.905-0.931 at 0.12),
  /// its recall 0.911-0.924.
  float max_curvature = 0.04f;
  /// A pixel with a return in one frame only moves (the brief of Bedkowski §5 and KTH: new and
  /// vanished points are dynamic).
  bool appear_vanish = true;
  /// A change is explained, and no motion, when the current surface was seen within this many
  /// pixels in the previous frame or the previous surface is still seen that near: the
  /// Kinect's lateral noise (sigma 0.5-0.8 px) moves static edges by about a pixel. 0: off.
  int search_px = 1;
  /// The Kinect's projector sits `baseline` metres to the right (+x) of its camera. A pixel that
  /// vanishes because a nearer surface of the current frame now blocks the projector is in its
  /// shadow, not moving: within f b (1/z_near - 1/z) + shadow_margin_px pixels left of that
  /// surface (the margin: the 9x9 correlation window drops pixels beside edges). Likewise a
  /// pixel that appears from a shadow of the previous frame. 0: off.
  float baseline = 0.075f;
  int shadow_margin_px = 4;
  /// KTH Algorithm 1's first clean-up: a moving pixel with fewer moving 8-neighbours is noise.
  /// 6 (KTH: 4) against the structured-light sensor's correlated noise, which flags pixels in
  /// clumps; with the rim restored (below) the regions keep their outline.
  int min_neighbours = 6;
  /// ... which also takes a pixel off every region's rim, as the lateral-noise explanation
  /// (search_px) takes a moving surface's outermost ring; with this on, a changed or explained
  /// pixel that touches a pixel the test kept comes back (hysteresis: lone noise and static
  /// edges stay gone). Seeds 1-5 of the default sequence on `kinect` noise, worst pair: recall
  /// 0.911-0.924 -> 0.927-0.940, precision 0.963-0.972 -> 0.957-0.968 (explained pixels too,
  /// against changed pixels only).
  bool restore_rim = true;
  /// The second: 8-connected regions with fewer pixels are dropped.
  int min_region_pixels = 40;
  /// ... and regions whose pixels moved by their normals' turn alone, save a share below
  /// this: a moving object changes the depth somewhere in its region (its rim, where it
  /// comes nearer or leaves), while a patch of static surface whose correlated noise tilts
  /// its normals changes none. 0: off.
  float min_depth_share = 0.15f;
  int threads = 0;  ///< 0: all cores; results do not depend on it
};

/// One 8-connected region of the cleaned mask.
struct MotionRegion {
  int u_min = 0, v_min = 0, u_max = 0, v_max = 0;  ///< bounding box, inclusive, pixels
  int pixels = 0;                                  ///< mask pixels in the region
  int moved_here = 0, moved_away = 0;              ///< of those, with each flag
  /// Mean of the region's moving points (below); NaN when it has none.
  Eigen::Vector3f centroid = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  int points = 0;  ///< moving points in the region
};

struct MotionResult {
  int width = 0, height = 0;
  std::vector<std::uint8_t> mask;     ///< MotionFlags per pixel, row-major, after clean-up
  std::vector<MotionRegion> regions;  ///< in raster order of their first pixel
  /// The moving points: the current frame's points at mask pixels flagged kMovedHere (the
  /// surfaces that moved, where they are now), in raster order, with their pixel indices.
  std::vector<int> moving_indices;
  std::vector<Eigen::Vector3f> moving_points;
  std::size_t changed_pixels = 0;  ///< flagged by the per-pixel tests, before the clean-up
  std::size_t kept_pixels = 0;     ///< after the neighbour test, before the region test
  std::size_t moving_pixels = 0;   ///< after both clean-ups: the mask's non-zero pixels
};

/// The detector keeps its scratch buffers, so a sequence allocates nothing per frame.
class MotionDetector {
 public:
  explicit MotionDetector(MotionOptions options = {}) : options_(options) {}
  const MotionOptions& options() const { return options_; }

  /// `prev` and `cur` are organized clouds of the same size from the same static sensor (their
  /// intrinsics give the shadow width). Each NormalCloud is empty (no turn test) or holds one
  /// unit normal per point, NaN where unknown, and optionally curvatures (empty: all trusted).
  /// Throws std::invalid_argument when the sizes differ or a cloud is not organized.
  void detect(const OrganizedCloud& prev, const NormalCloud& prev_normals,
              const OrganizedCloud& cur, const NormalCloud& cur_normals, MotionResult& result);
  MotionResult detect(const OrganizedCloud& prev, const NormalCloud& prev_normals,
                      const OrganizedCloud& cur, const NormalCloud& cur_normals);

 private:
  MotionOptions options_;
  std::vector<std::uint8_t> changed_;  ///< per-pixel test, padded by one pixel of zeros
  std::vector<std::uint8_t> kept_;     ///< after the neighbour test, padded likewise
  std::vector<int> region_pixels_;     ///< flood-fill queue and each region's pixels
  std::vector<float> no_curvature_;    ///< zeros, for normals given without curvatures
  std::vector<int> row_counts_;        ///< per row: changed, kept and explained pixels
};

}  // namespace kinsim::core
