#include "harness/experiments/retrieval/retrieval_settings.hpp"

#include <sstream>

#include "common/numbers.hpp"

namespace kinsim::harness {

std::vector<recognition::RetrievalOptions> retrieval_candidates() {
  std::vector<recognition::RetrievalOptions> out;
  for (bool by_distance : {false, true}) out.push_back({by_distance, 0, 0.0f, true});
  for (bool width : {true, false})
    for (bool by_distance : {false, true})
      for (std::size_t rerank : {30, 100, 200})
        for (float w : {64.0f, 128.0f, 256.0f, 512.0f, 1024.0f})
          out.push_back({by_distance, rerank, w, width});
  // Then the first 200 re-ranked by the size and the height profile together: instances of
  // one generator differ in seat height, shelf count, top height, where the profile's point
  // shares and band widths differ across the line of sight, through the depth noise.
  for (float w : {128.0f, 256.0f, 512.0f})
    for (float share : {256.0f, 512.0f, 1024.0f})
      for (float band_width : {0.0f, 32.0f, 64.0f}) {
        recognition::RetrievalOptions o{false, 200, w, true};
        o.profile_share_weight = share;
        o.profile_width_weight = band_width;
        out.push_back(o);
      }
  return out;
}

nlohmann::json options_json(const recognition::RetrievalOptions& o) {
  return {{"nearest_distance_only", o.nearest_distance_only},
          {"rerank", o.rerank},
          {"extent_weight", o.extent_weight},
          {"extent_width", o.extent_width},
          {"profile_share_weight", o.profile_share_weight},
          {"profile_width_weight", o.profile_width_weight}};
}

std::string options_text(const recognition::RetrievalOptions& o) {
  std::ostringstream s;
  s << (o.nearest_distance_only ? "views at the query's distance" : "all views");
  const bool reranked =
      o.rerank && (o.extent_weight > 0 || o.profile_share_weight > 0 || o.profile_width_weight > 0);
  if (!reranked) return s.str() + ", chi-square order";
  s << ", first " << o.rerank << " re-ranked by chi-square";
  if (o.extent_weight > 0)
    s << " + " << o.extent_weight << " x extent mismatch (m; top, height"
      << (o.extent_width ? ", width)" : ")");
  if (o.profile_share_weight > 0)
    s << " + " << o.profile_share_weight << " x height-profile share L1 distance";
  if (o.profile_width_weight > 0)
    s << " + " << o.profile_width_weight << " x height-profile band width mismatch (m)";
  return s.str();
}

std::vector<NamedDescriptor> descriptor_candidates() {
  std::vector<NamedDescriptor> out;
  recognition::ObjectVfhOptions base;
  base.normal_radius_per_metre = 0.03f;
  out.emplace_back("normals r = max(5 cm, 3 cm per m of distance)", base);
  for (float angle : {0.02f}) {
    recognition::ObjectVfhOptions smoothed = base;
    smoothed.smoothing_half_angle = angle;
    out.emplace_back("points smoothed along their lines of sight (" + fixed(angle, 2) + " rad, " +
                         fixed(smoothed.smoothing_sigmas, 0) +
                         " x the Kinect's noise), then normals r = max(5 cm, 3 cm per m)",
                     smoothed);
  }
  return out;
}

}  // namespace kinsim::harness
