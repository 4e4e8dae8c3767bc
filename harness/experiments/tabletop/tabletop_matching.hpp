#pragma once
/// `kinsim experiment tabletop`'s classes and how a cluster is matched: the table's
/// segmentation, a cluster's height above it, and the nearest training view among the classes
/// the height gate admits.

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "common/numbers.hpp"
#include "core/cloud/organized_cloud.hpp"
#include "recognition/cvfh/cvfh_recognizer.hpp"
#include "recognition/cvfh/height_gate.hpp"
#include "recognition/segmentation/segmentation.hpp"

namespace kinsim::harness {

inline constexpr double kDeg = kPi / 180.0;

/// The known classes and the distractors' generators.
const std::vector<std::string>& tabletop_classes();
const std::vector<std::string>& tabletop_distractors();
bool is_known(const std::string& name);

recognition::SegmentationOptions table_segmentation(int threads);

/// m: the top of cluster `indices` above the segmentation's table plane; NaN without a plane.
double cluster_height(const core::OrganizedCloud& cloud, const recognition::Segmentation& seg,
                      const std::vector<std::uint32_t>& indices);

/// The nearest training view of a cluster `height` m high among the classes `gate` admits
/// (all classes without a gate; `excluded`: an instance the gate leaves out), each class
/// searched exactly in its own recognizer; equal distances go to the class listed first. The
/// label is the class when within its rejection distance, else "unknown".
struct AdmittedMatch {
  std::string label = "unknown";
  std::string nearest_class;  ///< empty when no class was admitted
  double distance = std::numeric_limits<double>::infinity();
};
AdmittedMatch nearest_admitted(const std::map<std::string, recognition::CvfhRecognizer>& by_class,
                               const recognition::HeightGate* gate, double height, int excluded,
                               const std::vector<core::VfhSignature>& signatures,
                               const recognition::CvfhRecognizer* thresholds);

/// The q-quantile of sorted values (nearest rank), 0 when there are none.
double percentile(const std::vector<double>& sorted, double q);

}  // namespace kinsim::harness
