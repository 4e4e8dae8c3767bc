#include "recognition/local/point_features.hpp"

#include "common/parallel.hpp"

namespace kinsim::recognition {

namespace {

bool has_shape(PointFeatureKind kind) {
  return kind == PointFeatureKind::kCombined || kind == PointFeatureKind::kPfhShape;
}
bool has_pfh(PointFeatureKind kind) {
  return kind != PointFeatureKind::kFpfh;
}
bool has_fpfh(PointFeatureKind kind) {
  return kind == PointFeatureKind::kFpfh || kind == PointFeatureKind::kCombined;
}

}  // namespace

const char* point_feature_name(PointFeatureKind kind) {
  switch (kind) {
    case PointFeatureKind::kPfh:
      return "pfh";
    case PointFeatureKind::kFpfh:
      return "fpfh";
    case PointFeatureKind::kCombined:
      return "pfh+fpfh+curvature+multiscale-shape";
    case PointFeatureKind::kPfhShape:
      return "pfh+curvature+multiscale-shape";
  }
  return "?";
}

std::size_t point_feature_dims(PointFeatureKind kind) {
  const std::size_t pfh = std::tuple_size<core::PfhSignature>::value;
  const std::size_t fpfh = std::tuple_size<core::FpfhSignature>::value;
  switch (kind) {
    case PointFeatureKind::kPfh:
      return pfh;
    case PointFeatureKind::kFpfh:
      return fpfh;
    case PointFeatureKind::kCombined:
      return pfh + fpfh + 1 + kMultiScaleShapeValues;
    case PointFeatureKind::kPfhShape:
      return pfh + 1 + kMultiScaleShapeValues;
  }
  return 0;
}

FeatureRows point_features(const core::DescriptorInput& in, const std::vector<float>& curvature,
                           const std::vector<int>& indices, const PointFeatureOptions& options) {
  FeatureRows rows(point_feature_dims(options.kind));
  rows.values.reserve(indices.size() * rows.dims);
  std::vector<core::PfhSignature> pfh;
  std::vector<core::FpfhSignature> fpfh;
  if (has_pfh(options.kind)) pfh = core::compute_pfh(in, indices, options.radius, options.threads);
  if (has_fpfh(options.kind))
    fpfh = core::compute_fpfh(in, indices, options.radius, options.threads);
  std::vector<MultiScaleShape> shape;
  if (has_shape(options.kind)) {
    shape.resize(indices.size());
    parallel_for_chunks(indices.size(), options.threads, 8, [&](std::size_t b, std::size_t e) {
      for (std::size_t k = b; k < e; ++k)
        shape[k] = multiscale_shape(in, indices[k], options.radius);
    });
  }
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (!pfh.empty()) rows.values.insert(rows.values.end(), pfh[k].begin(), pfh[k].end());
    if (!fpfh.empty()) rows.values.insert(rows.values.end(), fpfh[k].begin(), fpfh[k].end());
    if (has_shape(options.kind)) {
      rows.values.push_back(curvature[std::size_t(indices[k])]);
      rows.values.insert(rows.values.end(), shape[k].begin(), shape[k].end());
    }
  }
  return rows;
}

}  // namespace kinsim::recognition
