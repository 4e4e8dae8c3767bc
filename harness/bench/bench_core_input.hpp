#pragma once
/// The organized clouds `kinsim bench core` measures on: a frame of the default scene rendered
/// with noise on at each resolution, or a real frame from a PCD file and its 2x2-binned half.

#include <string>
#include <vector>

#include "core/cloud/organized_cloud.hpp"
#include "harness/bench/bench.hpp"

namespace kinsim::harness {

struct CoreBenchInput {
  std::string sensor;  ///< kinect-vga or kinect-qvga
  std::string source;  ///< what the cloud is, for the report
  core::OrganizedCloud cloud;
};

/// One input per requested resolution, VGA first; throws UsageError for a bad file or sensor.
std::vector<CoreBenchInput> core_bench_inputs(const CoreBenchOptions& options);

/// Every second pixel of every second row, as the Kinect's QVGA mode bins its VGA image, with
/// intrinsics refitted to the new grid.
core::OrganizedCloud bin_half(const core::OrganizedCloud& cloud);

}  // namespace kinsim::harness
