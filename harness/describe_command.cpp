/// `kinsim describe IN.pcd OUT.pcd --descriptor pfh|fpfh --radius R [--indices FILE]
/// [--threads N]`: PFH or FPFH signatures of a PCD cloud with normals (what `kinsim normals`
/// writes), saved as PCL saves a PointCloud<PFHSignature125> or <FPFHSignature33>.

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "core/features/descriptors.hpp"
#include "core/io/pcd_cloud.hpp"
#include "core/search/organized_search.hpp"
#include "harness/command.hpp"

namespace kinsim::cli {

namespace {

/// Unorganized clouds are searched by brute force (every point per query); above this size
/// that takes minutes, so such clouds are refused instead.
constexpr std::size_t kMaxUnorganizedPoints = 50000;

struct DescribeArgs {
  std::string in, out, descriptor, indices;
  float radius = 0.0f;
  int threads = 0;
};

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

void run_describe(const DescribeArgs& a) {
  if (a.descriptor != "pfh" && a.descriptor != "fpfh")
    throw UsageError("--descriptor must be pfh or fpfh, not '" + a.descriptor + "'");
  if (!(a.radius > 0.0f)) throw UsageError("--radius must be > 0 (metres)");
  if (a.threads < 0) throw UsageError("--threads must be >= 0");
  if (!std::filesystem::exists(a.in)) throw UsageError(a.in + ": no such file");

  core::PcdCloud pcd;
  try {
    pcd = core::read_pcd(a.in);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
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

  std::optional<core::OrganizedCloud> organized;
  std::unique_ptr<core::RadiusSearch> search;
  if (pcd.height > 1) {
    organized = core::to_organized_cloud(pcd);
    search = std::make_unique<core::OrganizedWindowSearch>(*organized);
  } else if (pcd.points.size() > kMaxUnorganizedPoints) {
    std::ostringstream msg;
    msg << a.in << ": unorganized cloud of " << pcd.points.size()
        << " points; descriptors support at most " << kMaxUnorganizedPoints
        << " unorganized points";
    throw UsageError(msg.str());
  } else {
    search = std::make_unique<core::BruteForceSearch>(pcd.points);
  }
  const core::DescriptorInput in{pcd.points, pcd.normals, *search};
  try {
    if (a.descriptor == "pfh")
      core::write_pfh_pcd(a.out, core::compute_pfh(in, indices, a.radius, a.threads));
    else
      core::write_fpfh_pcd(a.out, core::compute_fpfh(in, indices, a.radius, a.threads));
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

void add_describe_command(CLI::App& app) {
  auto a = std::make_shared<DescribeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "describe", "PFH or FPFH descriptors of a cloud with normals (as PCL's estimators)");
  cmd->add_option("input", a->in, "Input .pcd with normals (e.g. from 'kinsim normals')")
      ->required();
  cmd->add_option("output", a->out, "Output .pcd (pcl::PFHSignature125 or FPFHSignature33)")
      ->required();
  cmd->add_option("--descriptor", a->descriptor, "pfh (125 bins) or fpfh (33 bins)")->required();
  cmd->add_option("--radius", a->radius, "Neighbourhood radius in metres")->required();
  cmd->add_option("--indices", a->indices,
                  "File of query point indices, one per line (default: every valid point)");
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->callback([a] { run_describe(*a); });
}

}  // namespace kinsim::cli
