#pragma once
/// PCL 1.13 doing the same work as the core, on the same cloud: the baselines of `kinsim bench
/// core`. The header is PCL-free; every PCL template lives in pcl_baseline.cpp, which is built
/// into its own module (kinsim_pcl_baseline.so) that the kinsim executable loads only when the
/// benchmark runs (baseline_module.hpp), so no other command pays for loading PCL and VTK.

#include <memory>
#include <string>
#include <vector>

#include "core/cloud/organized_cloud.hpp"
#include "core/features/descriptors.hpp"
#include "core/normals/normal_estimation.hpp"

namespace kinsim::harness {

/// Each method runs one PCL compute() and returns its wall time in milliseconds; the results
/// come back in the core's types (converted after the clock stops) so the bench can check that
/// both sides computed the same thing.
class PclBaseline {
 public:
  virtual ~PclBaseline() = default;

  /// pcl::NormalEstimation with a kd-tree radius search (single-threaded), viewpoint from the
  /// cloud; the tree is built inside compute(), as it is for every PCL feature.
  virtual double normals(float radius, core::NormalCloud& out) = 0;
  /// pcl::IntegralImageNormalEstimation, AVERAGE_3D_GRADIENT, with the core's fast-method
  /// depth-change factor and smoothing size.
  virtual double integral_image_normals(const core::NormalOptions& fast,
                                        core::NormalCloud& out) = 0;

  /// The normals PFH and FPFH read (converted once, outside the timings).
  virtual void set_normals(const core::NormalCloud& normals) = 0;
  /// pcl::PFHEstimation (single-threaded; PCL has no parallel PFH) of points[indices].
  virtual double pfh(const std::vector<int>& indices, float radius,
                     std::vector<core::PfhSignature>& out) = 0;
  /// pcl::FPFHEstimationOMP on `threads` threads, every point of the cloud.
  virtual double fpfh(float radius, int threads, std::vector<core::FpfhSignature>& out) = 0;

  /// pcl::io::savePCDFile of the points and the normals of set_normals() as pcl::PointNormal,
  /// binary or binary_compressed; pcl::io::loadPCDFile of such a file into pcl::PointNormal.
  virtual double save_pcd(const std::string& path, bool compressed) = 0;
  virtual double load_pcd(const std::string& path) = 0;
};

/// PCL's copy of `cloud` (a pcl::PointCloud<PointXYZ>, organized, not dense) in the loaded PCL
/// module; throws std::runtime_error when the module cannot be loaded.
std::unique_ptr<PclBaseline> make_pcl_baseline(const core::OrganizedCloud& cloud);

}  // namespace kinsim::harness
