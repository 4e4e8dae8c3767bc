#pragma once
/// `kinsim normals`, `kinsim describe` and `kinsim motion`: PCD clouds in, their normals,
/// descriptors or motion out, written as PCL writes them. Bad input throws UsageError.

#include <cstddef>
#include <string>

#include "core/features/vfh.hpp"
#include "core/io/pcd_cloud.hpp"
#include "harness/motion_run_options.hpp"

namespace kinsim::harness {

/// Unorganized clouds are searched by brute force (every point per query); above this size that
/// takes minutes, so such clouds are refused instead.
constexpr std::size_t kMaxUnorganizedPoints = 50000;

/// `path` read as a PCD cloud; a missing or unreadable file is a UsageError.
core::PcdCloud read_input_cloud(const std::string& path);
/// Throws UsageError when `pcd` (read from `path`) is unorganized and larger than
/// kMaxUnorganizedPoints; `what` names what is refused ("exact normals", "descriptors").
void check_unorganized_size(const core::PcdCloud& pcd, const std::string& path,
                            const std::string& what);

struct NormalsOptions {
  std::string in, out;
  float radius = 0.0f;
  std::string method = "exact";
  int threads = 0;
};
/// Normals and curvature of IN, written as an organized pcl::PointNormal PCD with IN's size.
void run_normals(const NormalsOptions& options);

struct DescribeOptions {
  std::string in, out, descriptor, indices;
  std::string vfh_mode = "pcl-compatible";
  float radius = 0.0f;  ///< 0: not given
  core::CvfhOptions cvfh;
  int threads = 0;
};
/// PFH or FPFH signatures of IN's points, or the VFH / CVFH signatures of a cluster, written as
/// PCL writes a PointCloud<PFHSignature125>, <FPFHSignature33> or <VFHSignature308>.
void run_describe(const DescribeOptions& options);

/// `kinsim motion PREV.pcd CUR.pcd --out DIR`: the two frames and the detector.
struct MotionPairOptions {
  std::string prev, cur, out;
  MotionRunOptions options;
  int threads = 0;
};
/// Motion between two organized frames of a static sensor: writes OUT/mask.png, regions.json,
/// moving.pcd and preview.png.
void run_motion(const MotionPairOptions& options);

}  // namespace kinsim::harness
