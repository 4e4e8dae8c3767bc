#pragma once
/// PCL 1.13 doing the same work as the core, on the same cloud: the baselines of `kinsim bench
/// core`. The header is PCL-free; every PCL template lives in pcl_baseline.cpp.

#include <memory>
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
  /// Copies `cloud` into a pcl::PointCloud<PointXYZ> (organized, not dense).
  explicit PclBaseline(const core::OrganizedCloud& cloud);
  ~PclBaseline();
  PclBaseline(const PclBaseline&) = delete;
  PclBaseline& operator=(const PclBaseline&) = delete;

  /// pcl::NormalEstimation with a kd-tree radius search (single-threaded), viewpoint from the
  /// cloud; the tree is built inside compute(), as it is for every PCL feature.
  double normals(float radius, core::NormalCloud& out);
  /// pcl::IntegralImageNormalEstimation, AVERAGE_3D_GRADIENT, with the core's fast-method
  /// depth-change factor and smoothing size.
  double integral_image_normals(const core::NormalOptions& fast, core::NormalCloud& out);

  /// The normals PFH and FPFH read (converted once, outside the timings).
  void set_normals(const core::NormalCloud& normals);
  /// pcl::PFHEstimation (single-threaded; PCL has no parallel PFH) of points[indices].
  double pfh(const std::vector<int>& indices, float radius, std::vector<core::PfhSignature>& out);
  /// pcl::FPFHEstimationOMP on `threads` threads, every point of the cloud.
  double fpfh(float radius, int threads, std::vector<core::FpfhSignature>& out);

 private:
  struct Clouds;
  std::unique_ptr<Clouds> clouds_;
};

}  // namespace kinsim::harness
