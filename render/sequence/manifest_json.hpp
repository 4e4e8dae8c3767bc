#pragma once
/// The JSON records every manifest kinsim writes shares (sequence manifest.json, dataset
/// manifest.jsonl and dataset.json), so a pose or a sensor reads the same in each.

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "render/sensor/sensor_model.hpp"

namespace kinsim {

/// {"position": [x, y, z], "orientation_wxyz": [w, x, y, z]}
inline nlohmann::json pose_json(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  const Eigen::Vector3d t = pose.translation();
  return {{"position", {t.x(), t.y(), t.z()}}, {"orientation_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

/// Name, resolution, intrinsics, baseline and range limits.
inline nlohmann::json sensor_json(const SensorModel& s) {
  return {{"name", s.name},
          {"width", s.width},
          {"height", s.height},
          {"fx", s.fx},
          {"fy", s.fy},
          {"cx", s.cx},
          {"cy", s.cy},
          {"baseline", s.baseline},
          {"min_range", s.min_range},
          {"max_range", s.max_range}};
}

}  // namespace kinsim
