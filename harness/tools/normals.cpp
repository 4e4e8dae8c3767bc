/// `kinsim normals IN.pcd OUT.pcd --radius R [--method exact|fast] [--threads N]`: surface normals
/// of a PCD cloud, written as an organized pcl::PointNormal PCD with IN's width and height.

#include <exception>

#include "core/io/pcd_cloud.hpp"
#include "core/normals/normal_estimation.hpp"
#include "harness/tools/cloud_tools.hpp"
#include "harness/usage.hpp"

namespace kinsim::harness {

void run_normals(const NormalsOptions& a) {
  if (!(a.radius > 0.0f)) throw UsageError("--radius must be > 0 (metres)");
  if (a.method != "exact" && a.method != "fast")
    throw UsageError("--method must be exact or fast, not '" + a.method + "'");
  if (a.threads < 0) throw UsageError("--threads must be >= 0");
  const core::PcdCloud pcd = read_input_cloud(a.in);
  core::NormalOptions options;
  options.radius = a.radius;
  options.threads = a.threads;
  options.method = a.method == "fast" ? core::NormalMethod::kFast : core::NormalMethod::kExact;

  core::NormalCloud normals;
  if (pcd.height > 1) {
    normals = core::estimate_normals(core::to_organized_cloud(pcd), options);
  } else if (options.method == core::NormalMethod::kFast) {
    throw UsageError(a.in + ": the fast method needs an organized cloud (HEIGHT > 1)");
  } else {
    // Exact normals of an unorganized cloud fall back to brute force (every pair tested).
    check_unorganized_size(pcd, a.in, "exact normals");
    const core::BruteForceSearch search(pcd.points);
    normals = core::estimate_normals(pcd.points, search, a.radius, pcd.viewpoint, a.threads);
  }
  try {
    core::write_point_normal_pcd(a.out, pcd.width, pcd.height, pcd.points, normals, pcd.viewpoint);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
}

}  // namespace kinsim::harness
