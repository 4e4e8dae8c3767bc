#pragma once
/// PCD files as the core reads and writes them: organized or unorganized clouds in ascii,
/// binary or binary_compressed (LZF) encoding with fields x y z [rgb|rgba] [normal_x normal_y
/// normal_z curvature] [label]; other fields are skipped. Output is PCL's pcl::PointNormal layout.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/cloud/organized_cloud.hpp"
#include "core/normals/normal_estimation.hpp"

namespace kinsim::core {

struct PcdCloud {
  int width = 0;
  int height = 0;  ///< 1 for an unorganized cloud
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint32_t> rgb;                       ///< empty unless the file has rgb or rgba
  std::vector<Eigen::Vector3f> normals;                 ///< empty unless the file has normal_x/y/z
  std::vector<float> curvature;                         ///< empty unless the file has curvature
  std::vector<std::uint32_t> labels;                    ///< empty unless the file has label
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();  ///< VIEWPOINT translation
};

/// Reads `path`; throws std::runtime_error naming the file and the cause.
PcdCloud read_pcd(const std::string& path);

/// The organized view of a PCD cloud, with intrinsics fitted to its grid (estimate_intrinsics)
/// so the window search can bound neighbourhoods; throws if the cloud is not organized.
OrganizedCloud to_organized_cloud(const PcdCloud& pcd);

/// Writes points with normals as PCL's savePCDFileBinary writes pcl::PointNormal: fields
/// x y z normal_x normal_y normal_z curvature, 28 packed bytes per point (PCL skips the padding).
void write_point_normal_pcd(const std::string& path, int width, int height,
                            const std::vector<Eigen::Vector3f>& points, const NormalCloud& normals,
                            const Eigen::Vector3f& viewpoint = Eigen::Vector3f::Zero());

/// LZF (liblzf) decompression of `in` into exactly `out_size` bytes; throws on corrupt input.
std::vector<char> lzf_decompress(const char* in, std::size_t in_size, std::size_t out_size);

}  // namespace kinsim::core
