/// The perception core's outputs on fixed inputs as golden cases: exact and fast normals, PFH,
/// FPFH, VFH (both modes) and CVFH (both modes), on PCL's bun0.pcd (with its own normals, so
/// the descriptors are checked apart from our normals) and on a rendered frame of the default
/// scene. Each output is stored as the SHA-256 of its float32 bytes (NaN written as one
/// canonical quiet NaN) and a few summary numbers a person can read.
///
/// The hashes are exact across CPUs: core/ compiles with -ffp-contract=off, so the SIMD clones
/// (AVX-512, AVX2, baseline) round every operation alike, and the results do not depend on the
/// thread count (the frame case checks 1 against 2 threads). What could still move them is a
/// different libm (atan2, acos in the pair features) or a different Embree code path for the
/// rendered frame's ray hits; the summary numbers then say whether the change is a rounding.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "core/features/descriptors.hpp"
#include "core/features/vfh.hpp"
#include "core/io/pcd_cloud.hpp"
#include "core/normals/normal_estimation.hpp"
#include "core/search/organized_search.hpp"
#include "harness/frame_cloud.hpp"
#include "harness/golden/golden_case.hpp"
#include "harness/scene_overrides.hpp"
#include "render/io/sha256.hpp"
#include "render/sequence/sequence_renderer.hpp"

#ifndef KINSIM_SOURCE_DIR
#define KINSIM_SOURCE_DIR "."
#endif

namespace kinsim::harness {

namespace {

using nlohmann::json;

constexpr float kRadius = 0.03f;  ///< m: normals, PFH and FPFH on both inputs
constexpr int kFramePoints = 64;  ///< PFH/FPFH query points of the frame (as bench core)

/// SHA-256 of consecutive float32 values, NaN canonicalized (payloads carry no meaning).
class FloatHash {
 public:
  void add(float v) {
    if (std::isnan(v)) v = std::numeric_limits<float>::quiet_NaN();
    unsigned char b[4];
    std::memcpy(b, &v, 4);
    sha_.update(b, 4);
  }
  std::string hex() { return sha_.hex_digest(); }

 private:
  Sha256 sha_{Sha256::Implementation::kPortable};
};

double finite_or_zero(double v) {
  return std::isfinite(v) ? v : 0.0;
}

json normals_json(const core::NormalCloud& n) {
  FloatHash h;
  for (const Eigen::Vector3f& v : n.normals) h.add(v.x()), h.add(v.y()), h.add(v.z());
  for (const float c : n.curvature) h.add(c);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double curvature = 0;
  std::size_t finite = 0;
  json first = nullptr;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n.normals[i].allFinite()) continue;
    if (first.is_null())
      first = {{"index", i},
               {"normal", {n.normals[i].x(), n.normals[i].y(), n.normals[i].z()}},
               {"curvature", n.curvature[i]}};
    ++finite, mean += n.normals[i].cast<double>(), curvature += n.curvature[i];
  }
  if (finite) mean /= double(finite), curvature /= double(finite);
  return {{"points", n.size()},
          {"finite", finite},
          {"mean_normal", {mean.x(), mean.y(), mean.z()}},
          {"mean_curvature", curvature},
          {"first_finite", first},
          {"sha256", h.hex()}};
}

template <std::size_t N>
json signatures_json(const std::vector<std::array<float, N>>& sigs) {
  FloatHash h;
  double sum = 0;
  std::size_t finite = 0;
  for (const auto& s : sigs) {
    for (const float v : s) h.add(v);
    if (!std::isfinite(s[0])) continue;
    ++finite;
    for (const float v : s) sum += finite_or_zero(v);
  }
  json first = json::array();  // the first signature's first nonzero bins, as [bin, value]
  if (!sigs.empty())
    for (std::size_t k = 0; k < N && first.size() < 6; ++k)
      if (sigs[0][k] != 0.0f) first.push_back({k, finite_or_zero(sigs[0][k])});
  return {{"signatures", sigs.size()},
          {"bins", N},
          {"finite", finite},
          {"mean_bin", finite ? sum / double(finite * N) : 0.0},
          {"first_nonzero_bins", first},
          {"sha256", h.hex()}};
}

json cluster_descriptors(const std::vector<Eigen::Vector3f>& points,
                         const std::vector<Eigen::Vector3f>& normals,
                         const std::vector<float>& curvature, const std::vector<int>& cluster,
                         const Eigen::Vector3f& viewpoint, core::CvfhOptions cvfh) {
  json out;
  for (const core::VfhMode mode : {core::VfhMode::kPclCompatible, core::VfhMode::kCorrected}) {
    const std::string name = mode == core::VfhMode::kPclCompatible ? "pcl-compatible" : "corrected";
    core::VfhOptions vfh;
    vfh.mode = mode;
    vfh.viewpoint = viewpoint;
    out["vfh_" + name] = signatures_json(
        std::vector<core::VfhSignature>{core::compute_vfh(points, normals, cluster, vfh)});
    cvfh.mode = mode;
    cvfh.viewpoint = viewpoint;
    const core::CvfhResult r = core::compute_cvfh(points, normals, curvature, cluster, cvfh);
    json cj = signatures_json(r.signatures);
    cj["regions"] = r.regions.size();
    out["cvfh_" + name] = cj;
  }
  return out;
}

/// PCL's Stanford bunny (397 points with normals and curvature), searched by brute force.
json bunny(const GoldenRun& run) {
  const std::string file = std::string(KINSIM_SOURCE_DIR) + "/tests/data/bun0.pcd";
  const core::PcdCloud pcd = core::read_pcd(file);
  if (pcd.normals.size() != pcd.points.size() || pcd.curvature.size() != pcd.points.size())
    throw std::runtime_error(file + ": no normals or curvature");
  const core::BruteForceSearch search(pcd.points);
  std::vector<int> all;
  for (std::size_t i = 0; i < pcd.points.size(); ++i)
    if (pcd.points[i].allFinite()) all.push_back(int(i));
  const core::DescriptorInput in{pcd.points, pcd.normals, search};
  // CVFH's defaults suit dense Kinect clouds (5 mm leaves); on the sparse bunny they find no
  // stable region, so wider settings make it segment (4 regions) and exercise the per-region path.
  core::CvfhOptions cvfh;
  cvfh.normal_radius = 0.02f;
  cvfh.curvature_threshold = 0.1f;
  cvfh.cluster_tolerance = 0.02f;
  cvfh.angle_threshold = 0.3f;
  cvfh.min_points = 20;
  cvfh.threads = run.threads;
  json out = cluster_descriptors(pcd.points, pcd.normals, pcd.curvature, all, pcd.viewpoint, cvfh);
  out["cvfh_options"] = {{"normal_radius_m", cvfh.normal_radius},
                         {"curvature_threshold", cvfh.curvature_threshold},
                         {"cluster_tolerance_m", cvfh.cluster_tolerance},
                         {"angle_threshold_rad", cvfh.angle_threshold},
                         {"min_points", cvfh.min_points}};
  out["input"] = {{"file", "tests/data/bun0.pcd"},
                  {"points", pcd.points.size()},
                  {"radius_m", kRadius},
                  {"descriptors_use", "the file's own normals and curvature"}};
  out["normals_exact"] =
      normals_json(core::estimate_normals(pcd.points, search, kRadius, pcd.viewpoint, run.threads));
  out["pfh"] = signatures_json(core::compute_pfh(in, all, kRadius, run.threads));
  out["fpfh"] = signatures_json(core::compute_fpfh(in, all, kRadius, run.threads));
  return out;
}

/// Frame 0 of the default scene at QVGA, rendered by the renderer.
Frame default_frame(const std::string& noise, int threads, SceneSpec& spec) {
  SceneOverrides scene;
  scene.sensor = "kinect-qvga";
  scene.noise = noise;
  spec = scene.load();
  SequenceRenderer renderer(spec, RenderOptions{threads});
  return renderer.render(0);
}

/// VFH and CVFH (CVFH's defaults) of the box of the noise-free frame: its three faces are the
/// stable regions. The box is found by its instance label.
json box_descriptors(int threads) {
  SceneSpec spec;
  const Frame f = default_frame("none", threads, spec);
  core::OrganizedCloud cloud;
  to_organized_cloud(f, cloud);
  core::NormalOptions o;
  o.radius = kRadius;
  o.threads = threads;
  const core::NormalCloud normals = core::estimate_normals(cloud, o);
  std::uint16_t box_id = 0;
  for (std::size_t k = 0; k < spec.objects.size(); ++k)
    if (spec.objects[k].name == "box") box_id = std::uint16_t(k + 1);
  std::vector<int> box;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (box_id && f.instance_id[i] == box_id && normals.normals[i].allFinite())
      box.push_back(int(i));
  if (box.size() < 50) throw std::runtime_error("default scene frame 0: the box is not in view");
  core::CvfhOptions cvfh;
  cvfh.threads = threads;
  json out = cluster_descriptors(cloud.points, normals.normals, normals.curvature, box,
                                 cloud.viewpoint, cvfh);
  out["box_points"] = box.size();
  return out;
}

/// Frame 0 of the default scene at QVGA with Kinect noise: exact and fast normals, PFH and FPFH
/// at 64 evenly spaced valid points; then the box's VFH and CVFH (box_descriptors).
json frame_descriptors(int threads) {
  SceneSpec spec;
  const Frame f = default_frame("kinect", threads, spec);
  core::OrganizedCloud cloud;
  to_organized_cloud(f, cloud);
  core::NormalOptions o;
  o.radius = kRadius;
  o.threads = threads;
  const core::NormalCloud exact = core::estimate_normals(cloud, o);
  o.method = core::NormalMethod::kFast;
  const core::NormalCloud fast = core::estimate_fast_normals(cloud, o);

  std::vector<int> valid;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.valid(i)) valid.push_back(int(i));
  if (valid.size() < std::size_t(kFramePoints))
    throw std::runtime_error("default scene frame 0: too few valid points");
  std::vector<int> queries;
  for (int k = 0; k < kFramePoints; ++k)
    queries.push_back(valid[std::size_t(k) * valid.size() / kFramePoints]);
  const core::OrganizedWindowSearch search(cloud);
  const core::DescriptorInput in{cloud.points, exact.normals, search};
  json out;
  out["input"] = {{"scene", spec.file},
                  {"sensor", "kinect-qvga"},
                  {"frame", 0},
                  {"seed", spec.seed},
                  {"noise", "kinect (normals, PFH, FPFH); none (the box's VFH, CVFH)"},
                  {"valid_points", valid.size()},
                  {"radius_m", kRadius}};
  out["box"] = box_descriptors(threads);
  out["normals_exact"] = normals_json(exact);
  out["normals_fast"] = normals_json(fast);
  out["pfh"] = signatures_json(core::compute_pfh(in, queries, kRadius, threads));
  out["fpfh"] = signatures_json(core::compute_fpfh(in, queries, kRadius, threads));
  return out;
}

GoldenCase descriptor_case(const std::string& name, const std::string& what,
                           std::function<json(const GoldenRun&)> compute) {
  GoldenCase c;
  c.name = name;
  c.file = name + ".json";
  c.fast = true;
  c.what = what;
  c.compute = std::move(compute);
  // Summaries to 1e-5 relative (they are sums of floats printed to JSON), then hashes exactly.
  c.compare = [](const json& golden, const json& now) {
    return hashed_difference(golden, now, {1e-5, 1e-7});
  };
  return c;
}

}  // namespace

std::vector<GoldenCase> descriptor_cases() {
  return {descriptor_case("descriptors_bun0",
                          "normals, PFH, FPFH, VFH and CVFH (both modes) of PCL's bun0.pcd", bunny),
          descriptor_case("descriptors_frame",
                          "exact and fast normals, PFH, FPFH, VFH and CVFH of a rendered QVGA "
                          "frame, identical with 1 and 2 threads",
                          [](const GoldenRun&) {
                            const json one = frame_descriptors(1), two = frame_descriptors(2);
                            if (auto d = first_difference(one, two, exact_rule()))
                              throw std::runtime_error("1 and 2 threads differ: " + d->what);
                            return one;
                          })};
}

}  // namespace kinsim::harness
