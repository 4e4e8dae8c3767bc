/// `kinsim classify MODEL CLOUD.pcd`: the class of a segmented object cloud by the model's VFH
/// SVM, or `unknown` where the model's novelty gate finds it farther from every training view
/// than new instances of the trained classes come; as JSON on stdout. An organized full frame is
/// segmented first (dominant plane removed, Euclidean clusters: recognition/segmentation) and each
/// cluster classified.

#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "harness/tools/model_tools.hpp"
#include "harness/usage.hpp"
#include "harness/vfh_model_file.hpp"
#include "recognition/segmentation/segmentation.hpp"

namespace kinsim::harness {

namespace {

nlohmann::json classify_points(const recognition::VfhRecognizer& model,
                               const std::vector<Eigen::Vector3f>& points,
                               const Eigen::Vector3f& viewpoint, const std::string& what,
                               int threads) {
  const core::VfhSignature s = query_signature(model, points, viewpoint, what, threads);
  const recognition::ClassPrediction p = model.classify(s);
  std::size_t valid = 0;
  for (const Eigen::Vector3f& q : points) valid += q.allFinite();
  nlohmann::json out = {{"class", p.unknown ? "unknown" : p.class_name},
                        {"confidence", p.confidence},
                        {"points", valid}};
  // A model with a novelty gate (kinsim train writes one) also says how far the query lies from
  // the training views (> 1: unknown) and what the SVM alone would have named it.
  if (p.novelty) out.update({{"novelty", *p.novelty}, {"svm_class", p.class_name}});
  return out;
}

}  // namespace

void run_classify(const ClassifyOptions& a) {
  const recognition::VfhRecognizer model = load_vfh_model(a.model);
  const core::PcdCloud cloud = load_query_cloud(a.cloud);
  if (cloud.height <= 1) {
    nlohmann::json out = {{"cloud", a.cloud}, {"model", a.model}, {"input", "object"}};
    out.update(classify_points(model, cloud.points, cloud.viewpoint, a.cloud, a.threads));
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  recognition::SegmentationOptions seg;
  seg.min_cluster_size = a.min_cluster;
  seg.threads = a.threads;
  const core::OrganizedCloud frame = core::to_organized_cloud(cloud);
  const recognition::Segmentation s = recognition::segment_objects(frame, seg);
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t c = 0; c < s.clusters.size(); ++c) {
    const recognition::ObjectCluster& cluster = s.clusters[c];
    std::vector<Eigen::Vector3f> points;
    points.reserve(cluster.indices.size());
    for (std::uint32_t i : cluster.indices) points.push_back(frame.points[i]);
    const Eigen::Vector3f& m = cluster.centroid;
    nlohmann::json o = {{"cluster", c}, {"centroid", {m.x(), m.y(), m.z()}}};
    try {
      o.update(classify_points(model, points, cloud.viewpoint, "cluster", a.threads));
    } catch (const UsageError& e) {
      o["class"] = nullptr;
      o["points"] = points.size();
      o["skipped"] = e.what();
    }
    objects.push_back(std::move(o));
  }
  nlohmann::json out = {{"cloud", a.cloud},
                        {"model", a.model},
                        {"input", "frame"},
                        {"plane_removed", s.plane.has_value()},
                        {"objects", objects}};
  std::printf("%s\n", out.dump(2).c_str());
}

}  // namespace kinsim::harness
