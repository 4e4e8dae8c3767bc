#pragma once
/// Which instances of a shape class a training set holds: seeds chosen so the set spans the
/// generator's sizes and proportions (procedural/shape_classes.hpp) rather than as many
/// independent draws, which need not reach the ends of the ranges.

#include <cstdint>
#include <vector>

#include "procedural/shape_classes.hpp"

namespace kinsim::harness {

/// `count` seeds of `shape` from the pool [first_seed, first_seed + pool) that span the
/// generator's sizes and proportions: farthest-point selection (from the pool's first seed) on
/// the logarithms of the instance's bounding-box extents, returned in ascending order. Ten
/// independent draws need not reach the ends of the ranges (the tori of seeds 1-10 stop at a
/// 28 cm major and 9 cm tube radius of the generator's 34 and 14 cm), and a test instance
/// drawn there would then lie outside everything trained on.
std::vector<std::uint64_t> covering_shape_seeds(procedural::ShapeClass shape, int count,
                                                std::uint64_t first_seed, int pool);

}  // namespace kinsim::harness
