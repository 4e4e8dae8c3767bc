#include "recognition/segmentation/background_subtraction.hpp"

#include <limits>
#include <stdexcept>

#include "core/motion/motion_detection.hpp"

namespace kinsim::recognition {

std::vector<std::uint8_t> foreground_mask(const core::OrganizedCloud& background,
                                          const core::OrganizedCloud& frame,
                                          const BackgroundOptions& options) {
  if (!background.organized() || !frame.organized())
    throw std::invalid_argument("background subtraction needs organized clouds");
  if (background.width != frame.width || background.height != frame.height)
    throw std::invalid_argument("the background and the frame differ in size");
  // The empty scene is the "previous frame" of KTH's Algorithm 1: what came nearer, or appeared,
  // is the foreground. Depth alone decides (no normal test): a static background has no motion
  // of its own that its normals would have to reveal.
  core::MotionOptions motion;
  motion.depth = options.depth;
  motion.appear_vanish = true;
  motion.search_px = options.search_px;
  motion.min_neighbours = options.min_neighbours;
  motion.min_region_pixels = options.min_region_pixels;
  motion.threads = options.threads;
  core::MotionDetector detector(motion);
  const core::MotionResult result = detector.detect(background, {}, frame, {});
  std::vector<std::uint8_t> mask(frame.size(), 0);
  for (std::size_t i = 0; i < mask.size(); ++i)
    mask[i] = (result.mask[i] & core::MotionFlags::kMovedHere) && frame.valid(i) ? 1 : 0;
  return mask;
}

core::OrganizedCloud masked(const core::OrganizedCloud& frame,
                            const std::vector<std::uint8_t>& mask) {
  if (mask.size() != frame.size())
    throw std::invalid_argument("the mask does not match the frame's size");
  core::OrganizedCloud out = frame;
  const Eigen::Vector3f invalid =
      Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i] == 0) out.points[i] = invalid;
  return out;
}

}  // namespace kinsim::recognition
