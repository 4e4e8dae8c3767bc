#include "harness/experiments/shapes/shape_coverage.hpp"

#include <algorithm>
#include <limits>

#include <Eigen/Geometry>

namespace kinsim::harness {

std::vector<std::uint64_t> covering_shape_seeds(procedural::ShapeClass shape, int count,
                                                std::uint64_t first_seed, int pool) {
  // Each candidate as the log of its bounding box's extents: sizes span a factor of ~5 and
  // proportions a factor of ~2, so equal steps in log space weigh them alike.
  std::vector<Eigen::Vector3d> where;
  for (int i = 0; i < pool; ++i) {
    const Model model = procedural::build_shape(shape, first_seed + std::uint64_t(i));
    Eigen::AlignedBox3d box;
    for (const ModelPart& part : model.parts)
      for (const Eigen::Vector3f& v : part.mesh.vertices) box.extend(v.cast<double>());
    where.push_back(box.sizes().cwiseMax(1e-6).array().log().matrix());
  }
  std::vector<int> chosen;
  std::vector<double> nearest(where.size(), std::numeric_limits<double>::infinity());
  int next = 0;
  while (int(chosen.size()) < std::min(count, pool)) {
    chosen.push_back(next);
    nearest[std::size_t(next)] = -1;
    for (std::size_t j = 0; j < where.size(); ++j)
      if (nearest[j] >= 0)
        nearest[j] = std::min(nearest[j], (where[j] - where[std::size_t(next)]).norm());
    // Ties: the lower seed.
    next = int(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
  }
  std::vector<std::uint64_t> seeds;
  for (int i : chosen) seeds.push_back(first_seed + std::uint64_t(i));
  std::sort(seeds.begin(), seeds.end());
  return seeds;
}

}  // namespace kinsim::harness
