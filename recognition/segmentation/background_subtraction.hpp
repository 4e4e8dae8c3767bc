#pragma once
/// Background subtraction (KTH §4.1): the pixels of a frame whose depth differs from that of the
/// empty scene, seen by the same static sensor, by more than the sensor's depth noise allows,
/// cleaned as KTH cleans its motion masks (8-neighbour rule, then small regions dropped).

#include <cstdint>
#include <vector>

#include "core/cloud/organized_cloud.hpp"
#include "core/motion/depth_change_threshold.hpp"

namespace kinsim::recognition {

struct BackgroundOptions {
  /// A pixel is foreground when it is nearer than the background by more than depth(z): the
  /// Kinect's axial noise and disparity step at that depth (core/motion), so a static surface's
  /// noise alone stays background.
  core::DepthChangeThreshold depth;
  /// KTH's 8-neighbour rule: a foreground pixel with fewer foreground 8-neighbours is noise.
  int min_neighbours = 4;
  /// 8-connected foreground regions with fewer pixels are dropped (the motion detector's
  /// default, `kinsim validate-motion`).
  int min_region_pixels = 40;
  /// Edge pixels that moved by the sensor's lateral noise (about a pixel) are not foreground.
  int search_px = 1;
  int threads = 0;  ///< 0: all cores; results do not depend on it
};

/// 1 at the pixels of `frame` that show something in front of `background` (nearer by more than
/// the threshold, or a return where the background had none), 0 elsewhere. Both clouds come from
/// the same static sensor and have the same size; throws std::invalid_argument otherwise.
std::vector<std::uint8_t> foreground_mask(const core::OrganizedCloud& background,
                                          const core::OrganizedCloud& frame,
                                          const BackgroundOptions& options = {});

/// `frame` with the points outside `mask` (0 there) set invalid (NaN), keeping its size, so the
/// organized neighbourhoods of what is left are those of the frame. Throws std::invalid_argument
/// when the mask does not match the frame.
core::OrganizedCloud masked(const core::OrganizedCloud& frame,
                            const std::vector<std::uint8_t>& mask);

}  // namespace kinsim::recognition
