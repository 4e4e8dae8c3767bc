#include "harness/experiments/tabletop/tabletop_matching.hpp"

#include <algorithm>

#include <Eigen/Core>

namespace kinsim::harness {

const std::vector<std::string>& tabletop_classes() {
  static const std::vector<std::string> classes = {"mug", "bowl", "box", "can", "bottle"};
  return classes;
}

const std::vector<std::string>& tabletop_distractors() {
  static const std::vector<std::string> distractors = {"ball", "funnel", "ring"};
  return distractors;
}

bool is_known(const std::string& name) {
  const std::vector<std::string>& classes = tabletop_classes();
  return std::find(classes.begin(), classes.end(), name) != classes.end();
}

recognition::SegmentationOptions table_segmentation(int threads) {
  recognition::SegmentationOptions o;
  o.objects_on_plane = true;
  // 1 cm: the table's noise at 1.1 m is about 3 mm (sigma) plus a 3 mm disparity step; what
  // it cuts off each object's foot the training views drop too.
  o.plane_distance = 0.01;
  o.min_cluster_size = 40;
  o.threads = threads;
  return o;
}

double cluster_height(const core::OrganizedCloud& cloud, const recognition::Segmentation& seg,
                      const std::vector<std::uint32_t>& indices) {
  if (!seg.plane) return std::numeric_limits<double>::quiet_NaN();
  std::vector<Eigen::Vector3f> points;
  points.reserve(indices.size());
  for (const std::uint32_t px : indices) points.push_back(cloud.points[px]);
  return recognition::height_above_plane(points, *seg.plane);
}

AdmittedMatch nearest_admitted(const std::map<std::string, recognition::CvfhRecognizer>& by_class,
                               const recognition::HeightGate* gate, double height, int excluded,
                               const std::vector<core::VfhSignature>& signatures,
                               const recognition::CvfhRecognizer* thresholds) {
  AdmittedMatch best;
  for (const std::string& cls : tabletop_classes()) {
    if (gate && !gate->admits(cls, height, excluded)) continue;
    const auto it = by_class.find(cls);
    if (it == by_class.end()) continue;
    const double d = it->second.match(signatures).distance;
    if (d < best.distance) best.distance = d, best.nearest_class = cls;
  }
  if (!best.nearest_class.empty() &&
      (!thresholds || best.distance <= thresholds->reject_distance(best.nearest_class)))
    best.label = best.nearest_class;
  return best;
}

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const std::size_t k =
      std::min(sorted.size() - 1, std::size_t(q * double(sorted.size() - 1) + 0.5));
  return sorted[k];
}

}  // namespace kinsim::harness
