/// The training instances' seed selection (harness/experiments/shapes/shape_coverage.cpp, in
/// kinsim::harness): the chosen instances reach the ends of the generator's size and proportion
/// ranges that the pool holds, which the first seeds alone do not.

#include <gtest/gtest.h>

#include <algorithm>

#include "harness/experiments/shapes/shape_coverage.hpp"

namespace {

using kinsim::harness::covering_shape_seeds;
using kinsim::procedural::ShapeClass;

/// The instance's bounding-box extents.
Eigen::Vector3d extents(ShapeClass shape, std::uint64_t seed) {
  const kinsim::Model model = kinsim::procedural::build_shape(shape, seed);
  Eigen::AlignedBox3d box;
  for (const kinsim::ModelPart& part : model.parts)
    for (const Eigen::Vector3f& v : part.mesh.vertices) box.extend(v.cast<double>());
  return box.sizes();
}

/// Per axis, the smallest and largest extent over `seeds`.
std::pair<Eigen::Vector3d, Eigen::Vector3d> extent_range(ShapeClass shape,
                                                         const std::vector<std::uint64_t>& seeds) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Zero();
  for (std::uint64_t s : seeds) {
    const Eigen::Vector3d e = extents(shape, s);
    lo = lo.cwiseMin(e), hi = hi.cwiseMax(e);
  }
  return {lo, hi};
}

TEST(ShapeCoverage, SeedsAreDistinctAscendingInThePool) {
  const auto seeds = covering_shape_seeds(ShapeClass::kCylinder, 10, 1, 100);
  ASSERT_EQ(seeds.size(), 10u);
  EXPECT_TRUE(std::is_sorted(seeds.begin(), seeds.end()));
  EXPECT_EQ(std::adjacent_find(seeds.begin(), seeds.end()), seeds.end());
  EXPECT_EQ(seeds.front(), 1u);  // the selection starts from the pool's first seed
  EXPECT_LE(seeds.back(), 100u);
  EXPECT_EQ(covering_shape_seeds(ShapeClass::kCylinder, 10, 1, 100), seeds);
  EXPECT_EQ(covering_shape_seeds(ShapeClass::kSphere, 8, 1, 5).size(), 5u);
}

TEST(ShapeCoverage, ReachesThePoolsExtremesWhereTheFirstSeedsDoNot) {
  std::vector<std::uint64_t> pool, first;
  for (std::uint64_t s = 1; s <= 100; ++s) pool.push_back(s);
  for (std::uint64_t s = 1; s <= 10; ++s) first.push_back(s);
  for (ShapeClass shape : {ShapeClass::kTorus, ShapeClass::kCylinder, ShapeClass::kCone}) {
    const auto [pool_lo, pool_hi] = extent_range(shape, pool);
    const auto [lo, hi] = extent_range(shape, covering_shape_seeds(shape, 10, 1, 100));
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_LE(lo[axis], 1.05 * pool_lo[axis]) << int(shape) << " axis " << axis;
      EXPECT_GE(hi[axis], 0.95 * pool_hi[axis]) << int(shape) << " axis " << axis;
    }
  }
  // The tori of seeds 1-10 stop short of the largest in the pool (their tube's 2 x 9.4 cm
  // across the hole's axis, x, against 2 x 13.6 cm).
  const auto [first_lo, first_hi] = extent_range(ShapeClass::kTorus, first);
  const auto [pool_lo, pool_hi] = extent_range(ShapeClass::kTorus, pool);
  EXPECT_LT(first_hi.x(), 0.8 * pool_hi.x());
}

}  // namespace
