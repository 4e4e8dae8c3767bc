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

enum class PcdEncoding { kBinary, kBinaryCompressed };

/// Writes points with normals as PCL's savePCDFileBinary writes pcl::PointNormal: fields
/// x y z normal_x normal_y normal_z curvature, 28 packed bytes per point (PCL skips the padding);
/// or, kBinaryCompressed, as savePCDFileBinaryCompressed: the same fields field by field (all
/// x, then all y, ...), LZF-compressed (on `threads` threads; the bytes do not depend on it).
void write_point_normal_pcd(const std::string& path, int width, int height,
                            const std::vector<Eigen::Vector3f>& points, const NormalCloud& normals,
                            const Eigen::Vector3f& viewpoint = Eigen::Vector3f::Zero(),
                            PcdEncoding encoding = PcdEncoding::kBinary, int threads = 0);

/// Appends PCD's binary_compressed body of the data laid out field by field (every point's
/// first field, then every point's second, ...): its compressed and plain sizes (uint32 each),
/// then the LZF stream. Throws when the data is too large for the sizes.
void append_pcd_compressed_body(std::string& out, const char* field_major, std::size_t size,
                                int threads = 0);

/// LZF (liblzf) decompression of `in` into exactly `out_size` bytes; throws on corrupt input.
std::vector<char> lzf_decompress(const char* in, std::size_t in_size, std::size_t out_size);
/// The same into `out`, which has room for exactly `out_size` bytes.
void lzf_decompress(const char* in, std::size_t in_size, char* out, std::size_t out_size);
/// Appends the LZF compression of `in` to `out`, a stream any liblzf decoder (PCL's) reads;
/// blocks of the input compress in parallel on `threads` threads (0: all), with the same bytes
/// for every thread count.
void lzf_compress(const char* in, std::size_t size, std::string& out, int threads = 0);

}  // namespace kinsim::core
