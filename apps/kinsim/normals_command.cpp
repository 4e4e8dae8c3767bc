/// `kinsim normals IN.pcd OUT.pcd --radius R [--method exact|fast] [--threads N]`: surface normals
/// of a PCD cloud, written as an organized pcl::PointNormal PCD with IN's width and height.

#include <memory>

#include "apps/kinsim/commands.hpp"
#include "harness/tools/cloud_tools.hpp"

namespace kinsim::cli {

void add_normals_command(CLI::App& app) {
  auto a = std::make_shared<NormalsOptions>();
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
