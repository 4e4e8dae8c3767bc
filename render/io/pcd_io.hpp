#pragma once
/// PCD v0.7 writers, byte-compatible with what pcl::io::savePCDFileBinary writes, so PCL,
/// pcl_viewer and Open3D read the files unchanged. Writes are atomic.

#include <filesystem>
#include <string>

#include <Eigen/Geometry>

#include "render/frame/frame.hpp"
#include "render/mesh/point_set.hpp"

namespace kinsim {

/// Organized width x height cloud, DATA binary, FIELDS x y z rgba label (PCL's
/// PointXYZRGBL layout, which names its colour "rgba", TYPE U). x y z from frame.points (NaN
/// for no return), rgba = 0xff << 24 | r << 16 | g << 8 | b from frame.rgb,
/// label = frame.instance_id. VIEWPOINT is `viewpoint` (translation, then quaternion w x y z).
void write_frame_pcd(const std::filesystem::path& file, const Frame& frame,
                     const Eigen::Isometry3d& viewpoint = Eigen::Isometry3d::Identity());
/// The same file's bytes, for writers that hash before they write.
std::string frame_pcd_bytes(const Frame& frame,
                            const Eigen::Isometry3d& viewpoint = Eigen::Isometry3d::Identity());
/// The same into `bytes`, reusing its storage (no allocation or page faults per frame).
void frame_pcd_bytes(const Frame& frame, const Eigen::Isometry3d& viewpoint, std::string& bytes);

/// Unorganized cloud (height 1), DATA binary, FIELDS x y z, then rgb if colours are present,
/// then normal_x normal_y normal_z curvature if normals are present (PointXYZRGBNormal order).
void write_points_pcd(const std::filesystem::path& file, const PointSet& points);
std::string points_pcd_bytes(const PointSet& points);

}  // namespace kinsim
