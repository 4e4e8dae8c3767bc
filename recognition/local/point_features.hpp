#pragma once
/// The per-point descriptors shape classes are read from: PFH (Bedkowski §4.2 clusters these),
/// FPFH, or PFH with the point's curvature and the multi-scale shape (multiscale_shape.hpp),
/// with or without FPFH (the stronger classifier's input).

#include <cstddef>
#include <vector>

#include "core/features/descriptors.hpp"
#include "recognition/local/multiscale_shape.hpp"
#include "recognition/svm/feature_rows.hpp"

namespace kinsim::recognition {

enum class PointFeatureKind {
  kPfh,   ///< 125 PFH bins
  kFpfh,  ///< 33 FPFH bins
  /// PFH, FPFH, the curvature λ0 / (λ0 + λ1 + λ2), then the multi-scale shape at r, 2 r,
  /// 4 r: 183 values.
  kCombined,
  /// kCombined without FPFH: 150 values.
  kPfhShape,
};

const char* point_feature_name(PointFeatureKind kind);
std::size_t point_feature_dims(PointFeatureKind kind);

struct PointFeatureOptions {
  PointFeatureKind kind = PointFeatureKind::kPfhShape;
  /// m. 4 cm spans 6-10 QVGA pixels at 1-2 m, enough for a PFH to see the turn of a 3 cm
  /// cylinder or the second face of an edge, small enough that 64 signatures of the moving
  /// region stay within a QVGA frame's time on two cores.
  float radius = 0.04f;
  int threads = 0;  ///< 0: all cores; results do not depend on it
};

/// One row per entry of `indices` (valid points with finite normals; `curvature` per point of
/// the cloud, read only for kCombined and kPfhShape).
FeatureRows point_features(const core::DescriptorInput& in, const std::vector<float>& curvature,
                           const std::vector<int>& indices, const PointFeatureOptions& options);

}  // namespace kinsim::recognition
