/// `kinsim describe IN.pcd OUT.pcd --descriptor pfh|fpfh|vfh|cvfh`: PFH or FPFH signatures of
/// points, or the VFH / CVFH signatures of a cluster, of a PCD cloud with normals.

#include <exception>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/features/descriptors.hpp"
#include "core/features/vfh.hpp"
#include "core/io/pcd_cloud.hpp"
#include "core/search/organized_search.hpp"
#include "harness/progress.hpp"
#include "harness/tools/cloud_tools.hpp"
#include "harness/usage.hpp"

namespace kinsim::harness {

namespace {

/// One index per line (surrounding blanks allowed), each inside the cloud.
std::vector<int> read_indices(const std::string& path, std::size_t size) {
  std::ifstream file(path);
  if (!file) throw UsageError(path + ": cannot read the indices file");
  std::vector<int> indices;
  std::string line;
  for (int n = 1; std::getline(file, line); ++n) {
    std::istringstream in(line);
    long long i;
    std::string rest;
    if (!(in >> i) || (in >> rest))
      throw UsageError(path + ":" + std::to_string(n) + ": not a point index: '" + line + "'");
    if (i < 0 || static_cast<unsigned long long>(i) >= size)
      throw UsageError(path + ":" + std::to_string(n) + ": index " + std::to_string(i) +
                       " outside the cloud of " + std::to_string(size) + " points");
    indices.push_back(int(i));
  }
  if (file.bad()) throw UsageError(path + ": cannot read the indices file");
  return indices;
}

/// VFH or CVFH of the cluster `indices` (one signature, or one per stable region).
void describe_cluster(const DescribeOptions& a, const core::PcdCloud& pcd,
                      const std::vector<int>& indices, core::VfhMode mode) {
  std::vector<core::VfhSignature> signatures;
  if (a.descriptor == "vfh") {
    core::VfhOptions options;
    options.mode = mode;
    options.viewpoint = pcd.viewpoint;
    signatures.push_back(core::compute_vfh(pcd.points, pcd.normals, indices, options));
  } else {
    if (pcd.curvature.size() != pcd.points.size())
      throw UsageError(a.in +
                       ": no curvature field (CVFH drops high-curvature points; run "
                       "'kinsim normals' first)");
    core::CvfhOptions options = a.cvfh;
    options.mode = mode;
    options.viewpoint = pcd.viewpoint;
    options.threads = a.threads;
    if (a.radius > 0.0f) options.normal_radius = a.radius;
    signatures =
        core::compute_cvfh(pcd.points, pcd.normals, pcd.curvature, indices, options).signatures;
  }
  core::write_vfh_pcd(a.out, signatures);
}

}  // namespace

void run_describe(const DescribeOptions& a) {
  const bool cluster = a.descriptor == "vfh" || a.descriptor == "cvfh";
  if (!cluster && a.descriptor != "pfh" && a.descriptor != "fpfh")
    throw UsageError("--descriptor must be pfh, fpfh, vfh or cvfh, not '" + a.descriptor + "'");
  if (!cluster && !(a.radius > 0.0f))
    throw UsageError("--radius must be > 0 (metres) for " + a.descriptor);
  if (cluster && a.radius < 0.0f) throw UsageError("--radius must be > 0 (metres)");
  const std::optional<core::VfhMode> mode = core::parse_vfh_mode(a.vfh_mode);
  if (!mode)
    throw UsageError("--vfh-mode must be pcl-compatible or corrected, not '" + a.vfh_mode + "'");
  if (!(a.cvfh.cluster_tolerance > 0.0f)) throw UsageError("--cluster-tolerance must be > 0");
  if (!(a.cvfh.angle_threshold > 0.0f)) throw UsageError("--angle-threshold must be > 0");
  if (a.threads < 0) throw UsageError("--threads must be >= 0");
  const core::PcdCloud pcd = read_input_cloud(a.in);
  if (pcd.normals.size() != pcd.points.size())
    throw UsageError(a.in + ": no normal_x normal_y normal_z fields (run 'kinsim normals' first)");

  std::vector<int> indices;
  if (!a.indices.empty()) {
    indices = read_indices(a.indices, pcd.points.size());
  } else {
    for (std::size_t i = 0; i < pcd.points.size(); ++i)
      if (pcd.points[i].allFinite()) indices.push_back(int(i));
  }
  if (indices.empty()) throw UsageError(a.in + ": no query points");
  if (cluster) {
    for (const int i : indices)
      if (!pcd.points[i].allFinite())
        throw UsageError(a.indices + ": point " + std::to_string(i) +
                         " is invalid (NaN); a cluster holds valid points only");
    if (indices.size() < 2) throw UsageError(a.in + ": a cluster needs at least 2 points");
    try {
      describe_cluster(a, pcd, indices, *mode);
    } catch (const std::exception& e) {
      throw UsageError(e.what());
    }
    return;
  }

  check_unorganized_size(pcd, a.in, "descriptors");
  std::optional<core::OrganizedCloud> organized;
  std::unique_ptr<core::RadiusSearch> search;
  if (pcd.height > 1) {
    organized = core::to_organized_cloud(pcd);
    search = std::make_unique<core::OrganizedWindowSearch>(*organized);
  } else {
    search = std::make_unique<core::BruteForceSearch>(pcd.points);
  }
  const core::DescriptorInput in{pcd.points, pcd.normals, *search};
  try {
    // A large radius on a full frame runs for minutes: a progress line after the first second.
    std::optional<Progress> progress;
    const core::DescriptorProgress report = [&](std::size_t done, std::size_t total) {
      if (!progress) progress.emplace(a.descriptor, long(total), "points");
      progress->step(long(done));
    };
    if (a.descriptor == "pfh") {
      const auto signatures = core::compute_pfh(in, indices, a.radius, a.threads, report);
      progress.reset();
      core::write_pfh_pcd(a.out, signatures);
    } else {
      const auto signatures = core::compute_fpfh(in, indices, a.radius, a.threads, report);
      progress.reset();
      core::write_fpfh_pcd(a.out, signatures);
    }
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
}

}  // namespace kinsim::harness
