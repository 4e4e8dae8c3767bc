/// `kinsim describe IN.pcd OUT.pcd --descriptor pfh|fpfh|vfh|cvfh [--radius R] [--indices FILE]
/// [--vfh-mode pcl-compatible|corrected] [--threads N]`: PFH or FPFH signatures of points, or the
/// VFH / CVFH signatures of a cluster, of a PCD cloud with normals (what `kinsim normals`
/// writes), saved as PCL saves a PointCloud<PFHSignature125>, <FPFHSignature33> or
/// <VFHSignature308>.

#include <memory>

#include "apps/kinsim/commands.hpp"
#include "harness/tools/cloud_tools.hpp"

namespace kinsim::cli {

void add_describe_command(CLI::App& app) {
  auto a = std::make_shared<DescribeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "describe",
      "PFH, FPFH, VFH or CVFH descriptors of a cloud with normals (as PCL's estimators)");
  cmd->add_option("input", a->in, "Input .pcd with normals (e.g. from 'kinsim normals')")
      ->required();
  cmd->add_option("output", a->out,
                  "Output .pcd (pcl::PFHSignature125, FPFHSignature33 or VFHSignature308)")
      ->required();
  cmd->add_option("--descriptor", a->descriptor,
                  "pfh (125 bins), fpfh (33 bins), vfh or cvfh (308 bins)")
      ->required();
  cmd->add_option("--radius", a->radius,
                  "Neighbourhood radius in metres (pfh, fpfh); cvfh: radius of the normals it "
                  "recomputes (default 0.015); vfh: unused");
  cmd->add_option("--indices", a->indices,
                  "File of point indices, one per line: the query points (pfh, fpfh) or the "
                  "cluster (vfh, cvfh); default: every valid point");
  cmd->add_option("--vfh-mode", a->vfh_mode,
                  "vfh, cvfh: pcl-compatible (PCL 1.13's numbers) or corrected (f2/f3 binned "
                  "over [-1, 1]; see docs/descriptors.md)");
  cmd->add_option("--cluster-tolerance", a->cvfh.cluster_tolerance,
                  "cvfh: neighbour distance within a smooth region, metres (default 0.015)");
  cmd->add_option("--angle-threshold", a->cvfh.angle_threshold,
                  "cvfh: largest angle between neighbouring normals of a region, radians "
                  "(default 0.125)");
  cmd->add_option("--curvature-threshold", a->cvfh.curvature_threshold,
                  "cvfh: points curving more join no region (default 0.03)");
  cmd->add_option("--min-points", a->cvfh.min_points,
                  "cvfh: smallest stable region, points (default 50)");
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->callback([a] { run_describe(*a); });
}

}  // namespace kinsim::cli
