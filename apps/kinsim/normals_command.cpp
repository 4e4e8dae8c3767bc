/// `kinsim normals IN.pcd OUT.pcd --radius R [--method exact|fast] [--threads N]`: surface normals
/// of a PCD cloud, written as an organized pcl::PointNormal PCD with IN's width and height.

#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

#include "apps/kinsim/commands.hpp"
#include "core/io/pcd_cloud.hpp"
#include "core/normals/normal_estimation.hpp"

namespace kinsim::cli {

namespace {

/// Exact normals of an unorganized cloud fall back to brute force (every pair tested); above
/// this size that takes minutes, so such clouds are refused instead.
constexpr std::size_t kMaxUnorganizedPoints = 50000;

struct NormalsArgs {
  std::string in, out;
  float radius = 0.0f;
  std::string method = "exact";
  int threads = 0;
};

void run_normals(const NormalsArgs& a) {
  if (!(a.radius > 0.0f)) throw UsageError("--radius must be > 0 (metres)");
  if (a.method != "exact" && a.method != "fast")
    throw UsageError("--method must be exact or fast, not '" + a.method + "'");
  if (a.threads < 0) throw UsageError("--threads must be >= 0");
  if (!std::filesystem::exists(a.in)) throw UsageError(a.in + ": no such file");

  core::PcdCloud pcd;
  try {
    pcd = core::read_pcd(a.in);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
  core::NormalOptions options;
  options.radius = a.radius;
  options.threads = a.threads;
  options.method = a.method == "fast" ? core::NormalMethod::kFast : core::NormalMethod::kExact;

  core::NormalCloud normals;
  if (pcd.height > 1) {
    normals = core::estimate_normals(core::to_organized_cloud(pcd), options);
  } else if (options.method == core::NormalMethod::kFast) {
    throw UsageError(a.in + ": the fast method needs an organized cloud (HEIGHT > 1)");
  } else if (pcd.points.size() > kMaxUnorganizedPoints) {
    std::ostringstream msg;
    msg << a.in << ": unorganized cloud of " << pcd.points.size()
        << " points; exact normals support at most " << kMaxUnorganizedPoints
        << " unorganized points";
    throw UsageError(msg.str());
  } else {
    const core::BruteForceSearch search(pcd.points);
    normals = core::estimate_normals(pcd.points, search, a.radius, pcd.viewpoint, a.threads);
  }
  try {
    core::write_point_normal_pcd(a.out, pcd.width, pcd.height, pcd.points, normals, pcd.viewpoint);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

void add_normals_command(CLI::App& app) {
  auto a = std::make_shared<NormalsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "normals", "Surface normals and curvature of a PCD cloud (PCA, as PCL NormalEstimation)");
  cmd->add_option("input", a->in, "Input .pcd (organized; unorganized only for --method exact)")
      ->required();
  cmd->add_option("output", a->out, "Output .pcd (pcl::PointNormal, binary)")->required();
  cmd->add_option("--radius", a->radius, "Neighbourhood radius in metres (exact method)")
      ->required();
  cmd->add_option("--method", a->method,
                  "exact: every point within the radius (PCL's result); fast: integral-image "
                  "windows of 10 pixels, depth edges excluded");
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->callback([a] { run_normals(*a); });
}

}  // namespace kinsim::cli
