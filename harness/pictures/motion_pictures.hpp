#pragma once
/// Pictures of the perception core's results for people: normals as colours, motion masks over
/// the depth image.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "render/io/preview.hpp"

namespace kinsim::harness {

/// Each unit normal n as the colour (n + 1) / 2 (x red, y green, z blue; optical frame, so
/// surfaces facing the sensor are dark blue-ish); black where the normal is NaN.
Picture normals_picture(const std::vector<Eigen::Vector3f>& normals, int width, int height);

/// Grey depth (near bright, no return black, over [near, far] metres) with the detected mask
/// on top: moved here (came nearer, appeared) red, moved away (receded, vanished) blue, turned
/// (both flags) magenta.
Picture motion_mask_picture(const std::vector<float>& depth, const std::vector<std::uint8_t>& mask,
                            int width, int height, float near, float far);

/// Grey depth with detection against ground truth: both green, detected only (false positive)
/// red, ground truth only (missed) yellow.
Picture motion_truth_picture(const std::vector<float>& depth,
                             const std::vector<std::uint8_t>& detected,
                             const std::vector<std::uint8_t>& truth, int width, int height,
                             float near, float far);

}  // namespace kinsim::harness
