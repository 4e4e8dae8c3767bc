#pragma once
/// Histogram descriptors with PCL 1.13's numerics (Rusu et al. 2008, 2009; see
/// docs/descriptors.md): PFH (125 bins) and FPFH (33 bins), bin for bin what PFHEstimation and
/// FPFHEstimation give for the same points, normals and neighbourhoods.

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/search/radius_search.hpp"

namespace kinsim::core {

using PfhSignature = std::array<float, 125>;
using FpfhSignature = std::array<float, 33>;

/// f1..f4 of PCL's computePairFeatures: f1 = atan2(w·n2, u·n2), f2 = v·n2, f3 = u·d/|d|,
/// f4 = |d| in the Darboux frame of the source point, which is the one whose normal makes the
/// smaller angle with the connecting line. False (and all four 0) when the points coincide or
/// the line is parallel to the source normal. Float arithmetic in PCL's order, so the features
/// are bit-identical to PCL's and points near a bin edge fall into the same bin.
bool pair_features(const Eigen::Vector3f& p1, const Eigen::Vector3f& n1, const Eigen::Vector3f& p2,
                   const Eigen::Vector3f& n2, float& f1, float& f2, float& f3, float& f4);

/// Points and normals a descriptor reads; `search` finds the radius neighbourhoods (it must
/// search `points`). Normals may be NaN: PCL bins their NaN features into bin 0, and so do we.
struct DescriptorInput {
  const std::vector<Eigen::Vector3f>& points;
  const std::vector<Eigen::Vector3f>& normals;
  const RadiusSearch& search;
};

/// Called now and then while a descriptor runs, with the work done and the whole (points
/// described, and for FPFH also the SPFHs made), from one thread at a time: a long run's progress
/// line. Empty: never called.
using DescriptorProgress = std::function<void(std::size_t done, std::size_t total)>;

/// PFH of points[indices[k]] in entry k: every pair of the neighbourhood (the point included),
/// each bin 100 / (n(n−1)/2) per pair. All NaN for an invalid point, all 0 for a point alone in
/// its neighbourhood. `threads` 0 means all cores; results do not depend on it. Throws
/// std::out_of_range for an index outside the cloud.
std::vector<PfhSignature> compute_pfh(const DescriptorInput& in, const std::vector<int>& indices,
                                      float radius, int threads = 0,
                                      const DescriptorProgress& progress = {});

/// FPFH of points[indices[k]] in entry k: the SPFHs of its neighbours weighted by 1 / squared
/// distance (its own SPFH not added, as PCL does), each 11-bin block scaled to sum to 100 (all
/// 0 when no neighbour is at a nonzero distance). All NaN for an invalid point.
std::vector<FpfhSignature> compute_fpfh(const DescriptorInput& in, const std::vector<int>& indices,
                                        float radius, int threads = 0,
                                        const DescriptorProgress& progress = {});

/// Writes signatures as PCL's savePCDFileBinary writes a PointCloud<PFHSignature125> (field
/// "pfh", COUNT 125) or <FPFHSignature33> ("fpfh", COUNT 33): unorganized, one row each.
void write_pfh_pcd(const std::string& path, const std::vector<PfhSignature>& signatures);
void write_fpfh_pcd(const std::string& path, const std::vector<FpfhSignature>& signatures);

}  // namespace kinsim::core
