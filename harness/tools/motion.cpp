/// `kinsim motion PREV.pcd CUR.pcd --out DIR`: motion between two organized frames of a static
/// sensor → DIR/mask.png, DIR/regions.json, DIR/moving.pcd (and DIR/preview.png for people).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "core/io/pcd_cloud.hpp"
#include "core/motion/motion_detection.hpp"
#include "core/motion/motion_normals.hpp"
#include "harness/motion_run_options.hpp"
#include "harness/pictures/motion_pictures.hpp"
#include "harness/tools/cloud_tools.hpp"
#include "harness/usage.hpp"
#include "common/atomic_file.hpp"
#include "render/io/pcd_io.hpp"
#include "render/io/png_io.hpp"

namespace kinsim::harness {

namespace {

/// Everything about one input that the detector needs, checked at the boundary.
struct MotionInput {
  core::OrganizedCloud cloud;
  core::NormalCloud normals;
  bool normals_from_file = false;
};

MotionInput load(const std::string& path, const MotionRunOptions& o, int threads) {
  core::PcdCloud pcd = read_input_cloud(path);
  if (pcd.height <= 1)
    throw UsageError(path + ": cloud is not organized (HEIGHT " + std::to_string(pcd.height) +
                     "); motion detection needs width x height frames");
  MotionInput in;
  try {
    in.cloud = core::to_organized_cloud(pcd);
  } catch (const std::exception& e) {
    throw UsageError(path + ": " + e.what());
  }
  if (!pcd.normals.empty()) {
    in.normals.normals = std::move(pcd.normals);
    in.normals.curvature = std::move(pcd.curvature);
    in.normals_from_file = true;
  } else {
    const core::NormalOptions n = o.normal_options(threads);
    in.normals = n.method == core::NormalMethod::kFast ? core::estimate_motion_normals(in.cloud, n)
                                                       : core::estimate_normals(in.cloud, n);
  }
  return in;
}

nlohmann::json point_json(const Eigen::Vector3f& p) {
  if (!p.allFinite()) return nullptr;
  return {p.x(), p.y(), p.z()};
}

}  // namespace

void run_motion(const MotionPairOptions& a) {
  a.options.validate();
  if (a.threads < 0) throw UsageError("--threads must be >= 0");
  const MotionInput prev = load(a.prev, a.options, a.threads);
  const MotionInput cur = load(a.cur, a.options, a.threads);
  if (prev.cloud.width != cur.cloud.width || prev.cloud.height != cur.cloud.height)
    throw UsageError(a.cur + ": " + std::to_string(cur.cloud.width) + "x" +
                     std::to_string(cur.cloud.height) + " does not match " + a.prev + " (" +
                     std::to_string(prev.cloud.width) + "x" + std::to_string(prev.cloud.height) +
                     ")");

  core::MotionOptions options = a.options.motion;
  options.threads = a.threads;
  core::MotionDetector detector(options);
  const core::MotionResult r = detector.detect(prev.cloud, prev.normals, cur.cloud, cur.normals);
  const int W = r.width, H = r.height;

  nlohmann::json regions = nlohmann::json::array();
  for (const core::MotionRegion& g : r.regions)
    regions.push_back(
        {{"bbox", {{"u_min", g.u_min}, {"v_min", g.v_min}, {"u_max", g.u_max}, {"v_max", g.v_max}}},
         {"pixels", g.pixels},
         {"moved_here", g.moved_here},
         {"moved_away", g.moved_away},
         {"points", g.points},
         {"centroid", point_json(g.centroid)}});
  nlohmann::json options_json = a.options.json();
  if (prev.normals_from_file && cur.normals_from_file)
    options_json["normals"] = {{"method", "from the input files"}};
  const nlohmann::json report = {
      {"previous", a.prev},
      {"current", a.cur},
      {"width", W},
      {"height", H},
      {"mask_flags",
       {{"1", "moved here: the surface seen now came nearer, appeared or turned"},
        {"2", "moved away: the pixel now sees farther or nothing, or turned"}}},
      {"options", options_json},
      {"changed_pixels", r.changed_pixels},
      {"after_neighbour_test", r.kept_pixels},
      {"moving_pixels", r.moving_pixels},
      {"moving_points", r.moving_points.size()},
      {"regions", regions}};

  // Every check is done: now the files, each written to a temporary and renamed.
  const std::filesystem::path dir(a.out);
  std::vector<std::uint16_t> mask16(r.mask.begin(), r.mask.end());
  write_png_gray16(dir / "mask.png", W, H, mask16.data());
  PointSet moving;
  moving.points = r.moving_points;
  write_points_pcd(dir / "moving.pcd", moving);
  std::vector<float> depth(cur.cloud.size());
  for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = cur.cloud.points[i].z();
  const Picture pic = motion_mask_picture(depth, r.mask, W, H, 0.5f, 4.5f);
  write_png_rgb8(dir / "preview.png", pic.width, pic.height, pic.rgb.data());
  write_file_atomic(dir / "regions.json", report.dump(2) + "\n");
  std::printf(
      "motion: %zu moving pixels in %zu regions, %zu moving points -> %s/{mask.png, "
      "regions.json, moving.pcd, preview.png}\n",
      r.moving_pixels, r.regions.size(), r.moving_points.size(), a.out.c_str());
}

}  // namespace kinsim::harness
