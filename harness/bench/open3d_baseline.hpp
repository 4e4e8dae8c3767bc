#pragma once
/// Open3D 0.16 doing the work of the core on the same cloud: the second baseline of `kinsim
/// bench core`. The header is Open3D-free; Open3D's headers reach open3d_baseline.cpp alone,
/// built (when CMake finds Open3D) into its own module, kinsim_open3d_baseline.so, which the
/// kinsim executable loads only when the benchmark runs (baseline_module.hpp).

#include <memory>
#include <string>
#include <vector>

#include "core/cloud/organized_cloud.hpp"
#include "core/features/descriptors.hpp"
#include "core/normals/normal_estimation.hpp"

namespace kinsim::harness {

/// Open3D's point clouds are unorganized: the module keeps the cloud's valid points (in order)
/// and every result comes back on the organized grid, NaN at the invalid points. Each method
/// returns the wall time of the one Open3D call in milliseconds; the tree Open3D builds inside
/// the call is timed with it, as PCL's is.
class Open3dBaseline {
 public:
  virtual ~Open3dBaseline() = default;

  /// geometry::PointCloud::EstimateNormals with KDTreeSearchParamHybrid(radius, max_nn), or
  /// with KDTreeSearchParamRadius(radius) when max_nn is 0; Open3D's defaults otherwise (its
  /// fast closed-form eigen solve). Open3D leaves the sign of a normal unoriented; the result
  /// is flipped towards the viewpoint after the clock stops, as PCL and kinsim orient theirs.
  virtual double normals(float radius, int max_nn, core::NormalCloud& out) = 0;
  /// The normals ComputeFPFHFeature reads (converted once, outside the timings).
  virtual void set_normals(const core::NormalCloud& normals) = 0;
  /// pipelines::registration::ComputeFPFHFeature with KDTreeSearchParamRadius(radius), every
  /// valid point (NaN signatures at the invalid ones).
  virtual double fpfh(float radius, std::vector<core::FpfhSignature>& out) = 0;
};

/// Open3D's copy of `cloud` on `threads` OpenMP threads; null with `why` set when the module
/// was not built or cannot be loaded.
std::unique_ptr<Open3dBaseline> make_open3d_baseline(const core::OrganizedCloud& cloud, int threads,
                                                     std::string& why);

}  // namespace kinsim::harness
