#include "recognition/local/point_features.hpp"

#include <Eigen/Eigenvalues>

#include "common/parallel.hpp"

namespace kinsim::recognition {

namespace {

constexpr std::size_t kWideValues = 5;

/// Point and normal scatter of the 2 r neighbourhood of one point (see kCombined).
std::array<float, kWideValues> wide_shape(const core::DescriptorInput& in, int index, float radius,
                                          std::vector<int>& nb, std::vector<float>& d2) {
  std::array<float, kWideValues> out{};
  in.search.radius_search(std::size_t(index), radius, nb, d2);
  Eigen::Vector3d pm = Eigen::Vector3d::Zero(), nm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d pp = Eigen::Matrix3d::Zero(), nn = Eigen::Matrix3d::Zero();
  std::size_t points = 0, normals = 0;
  for (int j : nb) {
    const Eigen::Vector3d p = in.points[std::size_t(j)].cast<double>();
    pm += p, pp += p * p.transpose(), ++points;
    const Eigen::Vector3f& n = in.normals[std::size_t(j)];
    if (!n.allFinite()) continue;
    const Eigen::Vector3d nd = n.cast<double>();
    nm += nd, nn += nd * nd.transpose(), ++normals;
  }
  if (points < 3 || normals < 3) return out;
  pm /= double(points), nm /= double(normals);
  const Eigen::Matrix3d pc = pp / double(points) - pm * pm.transpose();
  const Eigen::Matrix3d nc = nn / double(normals) - nm * nm.transpose();
  const Eigen::Vector3d pe =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(pc, Eigen::EigenvaluesOnly).eigenvalues();
  const Eigen::Vector3d ne =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(nc, Eigen::EigenvaluesOnly).eigenvalues();
  const double sum = pe.sum();
  if (sum > 0) out[0] = float(pe[0] / sum), out[1] = float(pe[1] / sum);
  for (int k = 0; k < 3; ++k) out[std::size_t(2 + k)] = float(std::max(0.0, ne[k]));
  return out;
}

}  // namespace

const char* point_feature_name(PointFeatureKind kind) {
  switch (kind) {
    case PointFeatureKind::kPfh:
      return "pfh";
    case PointFeatureKind::kFpfh:
      return "fpfh";
    case PointFeatureKind::kCombined:
      return "pfh+fpfh+curvature+wide-scatter";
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
      return pfh + fpfh + 1 + kWideValues;
  }
  return 0;
}

FeatureRows point_features(const core::DescriptorInput& in, const std::vector<float>& curvature,
                           const std::vector<int>& indices, const PointFeatureOptions& options) {
  FeatureRows rows(point_feature_dims(options.kind));
  rows.values.reserve(indices.size() * rows.dims);
  std::vector<core::PfhSignature> pfh;
  std::vector<core::FpfhSignature> fpfh;
  if (options.kind != PointFeatureKind::kFpfh)
    pfh = core::compute_pfh(in, indices, options.radius, options.threads);
  if (options.kind != PointFeatureKind::kPfh)
    fpfh = core::compute_fpfh(in, indices, options.radius, options.threads);
  std::vector<std::array<float, kWideValues>> wide;
  if (options.kind == PointFeatureKind::kCombined) {
    wide.resize(indices.size());
    parallel_for_chunks(indices.size(), options.threads, 8, [&](std::size_t b, std::size_t e) {
      std::vector<int> nb;
      std::vector<float> d2;
      for (std::size_t k = b; k < e; ++k)
        wide[k] = wide_shape(in, indices[k], 2 * options.radius, nb, d2);
    });
  }
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (!pfh.empty()) rows.values.insert(rows.values.end(), pfh[k].begin(), pfh[k].end());
    if (!fpfh.empty()) rows.values.insert(rows.values.end(), fpfh[k].begin(), fpfh[k].end());
    if (options.kind == PointFeatureKind::kCombined)
      rows.values.push_back(curvature[std::size_t(indices[k])]);
    if (!wide.empty()) rows.values.insert(rows.values.end(), wide[k].begin(), wide[k].end());
  }
  return rows;
}

}  // namespace kinsim::recognition
