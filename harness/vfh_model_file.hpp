#pragma once
/// What `kinsim classify` and `kinsim recognize` share: reading a trained VFH model file and
/// describing a query cloud the way the model's training views were described.

#include <string>

#include "core/io/pcd_cloud.hpp"
#include "recognition/global/vfh_recognizer.hpp"

namespace kinsim::harness {

/// Reads MODEL; throws UsageError "MODEL: <cause>".
recognition::VfhRecognizer load_vfh_model(const std::string& path);

/// Reads CLOUD.pcd; throws UsageError "CLOUD: <cause>".
core::PcdCloud load_query_cloud(const std::string& path);

/// The VFH of `points` as the model's views were made, seen from the cloud's viewpoint;
/// throws UsageError "<what>: <cause>" for a cloud too small to describe.
core::VfhSignature query_signature(const recognition::VfhRecognizer& model,
                                   const std::vector<Eigen::Vector3f>& points,
                                   const Eigen::Vector3f& viewpoint, const std::string& what,
                                   int threads);

}  // namespace kinsim::harness
