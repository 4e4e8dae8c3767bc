#include "harness/validation/real_frame_plane.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace kinsim::harness {

namespace {

/// splitmix64: a portable seeded sequence (the standard distributions differ between
/// libraries, so the sample is drawn from raw 64-bit values).
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
};

std::vector<int> valid_indices(const std::vector<Eigen::Vector3f>& points) {
  std::vector<int> out;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].allFinite() && points[i].z() > 0) out.push_back(int(i));
  return out;
}

/// The plane through three points, or nullopt-like offset NaN when they are collinear.
PlaneFit plane_through(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector3d& c) {
  PlaneFit p;
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double len = n.norm();
  if (!(len > 1e-12)) {
    p.offset = NAN;
    return p;
  }
  p.normal = n / len;
  p.offset = -p.normal.dot(a);
  if (p.offset < 0) p.normal = -p.normal, p.offset = -p.offset;
  return p;
}

int count_inliers(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& sample,
                  const PlaneFit& plane, const PlaneFitOptions& options) {
  int n = 0;
  for (int i : sample)
    n += std::abs(plane.distance(points[i])) <= plane_inlier_threshold(points[i].z(), options);
  return n;
}

}  // namespace

double plane_inlier_threshold(double z, const PlaneFitOptions& options) {
  return options.threshold_factor * std::max(options.min_step, 2.85e-3 * z * z);
}

PlaneFit fit_plane_least_squares(const std::vector<Eigen::Vector3f>& points,
                                 const std::vector<int>& indices) {
  PlaneFit p;
  p.inliers = int(indices.size());
  if (indices.size() < 3) {
    p.offset = NAN;
    return p;
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : indices) mean += points[i].cast<double>();
  mean /= double(indices.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : indices) {
    const Eigen::Vector3d d = points[i].cast<double>() - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  p.normal = eig.eigenvectors().col(0).normalized();
  p.offset = -p.normal.dot(mean);
  if (p.offset < 0) p.normal = -p.normal, p.offset = -p.offset;
  return p;
}

std::vector<int> plane_inliers(const std::vector<Eigen::Vector3f>& points, const PlaneFit& plane,
                               const PlaneFitOptions& options) {
  std::vector<int> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    if (!p.allFinite() || !(p.z() > 0)) continue;
    if (std::abs(plane.distance(p)) <= plane_inlier_threshold(p.z(), options))
      out.push_back(int(i));
  }
  return out;
}

PlaneFit ransac_plane(const std::vector<Eigen::Vector3f>& points, const PlaneFitOptions& options) {
  const std::vector<int> valid = valid_indices(points);
  PlaneFit best;
  best.offset = NAN;
  if (valid.size() < 3) return best;
  // Scored on every k-th valid point: about 20000, plenty to rank candidate planes.
  std::vector<int> sample;
  const std::size_t stride = std::max<std::size_t>(1, valid.size() / 20000);
  for (std::size_t k = 0; k < valid.size(); k += stride) sample.push_back(valid[k]);
  SplitMix rng{options.seed};
  int best_count = -1;
  for (int it = 0; it < options.iterations; ++it) {
    const auto pick = [&] { return points[valid[rng.next() % valid.size()]].cast<double>(); };
    const Eigen::Vector3d a = pick(), b = pick(), c = pick();
    const PlaneFit candidate = plane_through(a, b, c);
    if (!std::isfinite(candidate.offset)) continue;
    const int count = count_inliers(points, sample, candidate, options);
    if (count > best_count) best = candidate, best_count = count;
  }
  return best;
}

void drop_isolated_pixels(std::vector<std::uint8_t>& mask, int width, int height,
                          int min_neighbours) {
  const std::vector<std::uint8_t> in = mask;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const std::size_t i = std::size_t(v) * width + u;
      if (!in[i]) continue;
      int n = 0;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if ((du || dv) && uu >= 0 && vv >= 0 && uu < width && vv < height)
            n += in[std::size_t(vv) * width + uu];
        }
      if (n < min_neighbours) mask[i] = 0;
    }
}

FramePlane fit_dominant_plane(const core::OrganizedCloud& cloud, const PlaneFitOptions& options) {
  FramePlane out;
  out.plane = ransac_plane(cloud.points, options);
  out.mask.assign(cloud.points.size(), 0);
  if (!std::isfinite(out.plane.offset)) return out;
  std::vector<int> inliers = plane_inliers(cloud.points, out.plane, options);
  for (int pass = 0; pass < 2 && inliers.size() >= 3; ++pass) {
    out.plane = fit_plane_least_squares(cloud.points, inliers);
    inliers = plane_inliers(cloud.points, out.plane, options);
  }
  out.plane.inliers = int(inliers.size());
  for (int i : inliers) out.mask[i] = 1;
  drop_isolated_pixels(out.mask, cloud.width, cloud.height, options.min_neighbours);
  out.mask_pixels = int(std::count(out.mask.begin(), out.mask.end(), 1));
  return out;
}

}  // namespace kinsim::harness
