#pragma once
/// The window limit of PCL's IntegralImageNormalEstimation (features/impl/
/// integral_image_normal.hpp): a pixel is a depth edge where its depth jumps to the right or
/// below by more than factor·(|z| + 1)·2 (or either depth is not finite); the chamfer distance
/// (weights 1 and 1.4, two raster passes) to the nearest edge pixel caps the smoothing window.

#include "core/cloud/organized_cloud.hpp"

namespace kinsim::core {

/// min(d, cap) for the pixels of rows [row_begin, row_end), row-major into `out`, d being
/// PCL's distance map (same mask, same weights and passes, including its flat-array reads
/// across row ends at the first and last columns), computed from those rows and ⌈cap⌉ + 1
/// rows either side only. That is exact: every path cheaper than cap stays within cap rows,
/// since each row step costs at least 1. So any split of the image into bands gives the
/// values the whole-image passes give.
void depth_edge_distance(const OrganizedCloud& cloud, float factor, float cap, int row_begin,
                         int row_end, float* out);

}  // namespace kinsim::core
