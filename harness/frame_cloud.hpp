#pragma once
/// A rendered frame as the perception core sees it: its organized points and the sensor's
/// intrinsics (the core never includes render/ headers, so the harness converts).

#include "core/cloud/organized_cloud.hpp"
#include "render/frame/frame.hpp"

namespace kinsim::harness {

/// Copies `frame`'s points into `cloud`, reusing its storage.
inline void to_organized_cloud(const Frame& frame, core::OrganizedCloud& cloud) {
  cloud.width = frame.width();
  cloud.height = frame.height();
  cloud.points = frame.points;
  cloud.intrinsics = {frame.sensor.fx, frame.sensor.fy, frame.sensor.cx, frame.sensor.cy};
  cloud.viewpoint = Eigen::Vector3f::Zero();
}

inline core::OrganizedCloud organized_cloud(const Frame& frame) {
  core::OrganizedCloud cloud;
  to_organized_cloud(frame, cloud);
  return cloud;
}

}  // namespace kinsim::harness
