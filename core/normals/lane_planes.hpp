#pragma once
/// PCA of a run's neighbourhoods (run_moments.hpp) for all its lanes at once: the covariance as
/// PCL forms it from the float sums, its smallest eigenpair by a branch-free solve that the
/// compiler vectorizes across lanes, and for each lane an estimate of how far PCL's own float
/// rounding could move its answer. A lane whose answer PCL's rounding could move by more than
/// kPclRoundingTolerance is left unsettled, for the caller to recompute exactly as PCL does.

#include <Eigen/Core>

#include "core/normals/run_moments.hpp"

namespace kinsim::core {

/// The estimated displacement (of a normal component or of the curvature) by PCL's rounding
/// above which a lane is recomputed in PCL's order and precision: the estimate (lane_planes.cpp
/// derives it) stays within a factor 3 of PCL's actual difference, so settled lanes lie within
/// the 1e-4 PCL agreement the exact normals promise.
constexpr double kPclRoundingTolerance = 3e-5;

struct LanePlanes {
  alignas(64) float nx[kRunLanes], ny[kRunLanes], nz[kRunLanes], curvature[kRunLanes];
  /// Bit k: lane k's normal and curvature above are final (NaN where it has fewer than 3
  /// neighbours); clear bits need the PCL-order computation.
  unsigned settled = 0;
};

/// `q` holds the lanes' query points (x, y, z rows of kRunLanes), `viewpoint` the sensor
/// origin the normals turn towards.
void lane_planes(const RunMoments& moments, const float (&q)[3][kRunLanes],
                 const Eigen::Vector3f& viewpoint, LanePlanes& out);

}  // namespace kinsim::core
