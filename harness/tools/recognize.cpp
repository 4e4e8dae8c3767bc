/// `kinsim recognize MODEL CLOUD.pcd [--k K] [--nearest-distance] [--camera-pose ... --rerank N
/// --extent-weight W [--extent-no-width] [--profile-share-weight S] [--profile-width-weight P]]`:
/// the K training views nearest to a segmented object cloud by the chi-square distance of their
/// VFHs (class, instance, pose, distance), as JSON on stdout; optionally searched at the training
/// distance nearest to the cloud's range only, and the first N re-ranked by the view's metric size
/// and height profile (recognition/global/view_retrieval.hpp), as `kinsim experiment retrieval`
/// chooses.

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "harness/tools/model_tools.hpp"
#include "harness/usage.hpp"
#include "harness/vfh_model_file.hpp"
#include "recognition/global/view_retrieval.hpp"

namespace kinsim::harness {

void run_recognize(const RecognizeOptions& a) {
  if (a.k < 1) throw UsageError("--k must be >= 1");
  const recognition::VfhRecognizer model = load_vfh_model(a.model);
  const core::PcdCloud cloud = load_query_cloud(a.cloud);
  if (cloud.height > 1)
    throw UsageError(a.cloud +
                     ": an organized full frame; recognize takes a segmented object "
                     "cloud (HEIGHT 1), such as a dataset's <key>.object.pcd");
  if (a.rerank < 0) throw UsageError("--rerank must be >= 0");
  if (!(a.extent_weight >= 0)) throw UsageError("--extent-weight must be >= 0");
  if (!(a.profile_share_weight >= 0)) throw UsageError("--profile-share-weight must be >= 0");
  if (!(a.profile_width_weight >= 0)) throw UsageError("--profile-width-weight must be >= 0");
  const bool by_extent = a.rerank > 0 && a.extent_weight > 0;
  const bool by_profile =
      a.rerank > 0 && (a.profile_share_weight > 0 || a.profile_width_weight > 0);
  const bool by_size = by_extent || by_profile;
  if (by_size && a.camera_pose.empty())
    throw UsageError(
        "--rerank with --extent-weight or a profile weight needs --camera-pose (the size is "
        "measured with the floor as reference)");
  const auto& records = model.database().records();
  if (by_extent && std::any_of(records.begin(), records.end(),
                               [](const recognition::ViewRecord& v) { return !v.extent; }))
    throw UsageError(a.model + ": its views carry no size (train the model again to re-rank)");
  if (by_profile && std::any_of(records.begin(), records.end(),
                                [](const recognition::ViewRecord& v) { return !v.profile; }))
    throw UsageError(a.model +
                     ": its views carry no height profile (train the model again to re-rank)");
  const core::VfhSignature s =
      query_signature(model, cloud.points, cloud.viewpoint, a.cloud, a.threads);
  std::optional<recognition::ViewExtent> extent;
  std::optional<recognition::HeightProfile> profile;
  if (!a.camera_pose.empty()) {
    const auto& p = a.camera_pose;
    Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
    camera.linear() = Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized().toRotationMatrix();
    camera.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    extent = recognition::view_extent(cloud.points, camera);
    profile = recognition::height_profile(cloud.points, camera);
  }
  const float range = recognition::median_range(cloud.points, cloud.viewpoint);
  recognition::RetrievalOptions options;
  options.nearest_distance_only = a.nearest_distance;
  options.rerank = static_cast<std::size_t>(a.rerank);
  options.extent_weight = a.extent_weight;
  options.extent_width = !a.extent_no_width;
  options.profile_share_weight = a.profile_share_weight;
  options.profile_width_weight = a.profile_width_weight;
  const recognition::ViewRetrieval retrieval(model.database());
  nlohmann::json matches = nlohmann::json::array();
  std::size_t rank = 1;
  for (const recognition::RetrievedView& m :
       retrieval.nearest(s, range, extent, profile, static_cast<std::size_t>(a.k), options)) {
    const recognition::ViewRecord& v = model.database().records()[m.index];
    const auto& p = v.object_in_camera;
    nlohmann::json match = {
        {"rank", rank++},
        {"class", v.class_name},
        {"instance", v.instance},
        {"sample", v.sample},
        {"sensor", v.sensor},
        {"azimuth_deg", v.azimuth_deg},
        {"distance", v.distance},
        {"object_in_camera",
         {{"position", {p[0], p[1], p[2]}}, {"orientation_wxyz", {p[3], p[4], p[5], p[6]}}}},
        {"chi_square", m.chi_square}};
    if (by_size) match["score"] = m.score;
    matches.push_back(match);
  }
  nlohmann::json out = {{"cloud", a.cloud}, {"model", a.model}, {"k", a.k}, {"matches", matches}};
  if (a.nearest_distance) {
    out["range"] = range;
    out["searched_distance"] = retrieval.nearest_distance(range);
  }
  // The novelty gate looks at the nearest view over all distances, as classify does: matches
  // are the views nearest in shape, `unknown` says whether any view is near enough to count.
  if (const std::optional<recognition::Novelty> n = model.novelty(s)) {
    out["novelty"] = n->score;
    out["unknown"] = n->unknown;
  }
  if (extent) out["extent"] = extent->figures();
  if (profile) out["profile"] = profile->figures();
  std::printf("%s\n", out.dump(2).c_str());
}

}  // namespace kinsim::harness
