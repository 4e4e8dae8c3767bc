#include "harness/bench/baseline_module.hpp"

#include <stdexcept>

#include "common/loadable_module.hpp"
#include "harness/bench/open3d_baseline.hpp"
#include "harness/bench/pcl_baseline.hpp"

namespace kinsim::harness {

void* baseline_entry(const std::string& name, const char* symbol, std::string& why) {
  const std::string file = "kinsim_" + name + "_baseline.so";
  const ModuleEntry m =
      module_entry(module_dirs("KINSIM_BASELINE_DIR", KINSIM_MODULE_INSTALL_DIR), file, symbol);
  why = m.entry ? "" : m.found ? m.why : file + " not found beside the kinsim executable";
  return m.entry;
}

std::unique_ptr<PclBaseline> make_pcl_baseline(const core::OrganizedCloud& cloud) {
  using Create = PclBaseline* (*)(const core::OrganizedCloud&);
  std::string why;
  const auto create =
      reinterpret_cast<Create>(baseline_entry("pcl", "kinsim_pcl_baseline_create", why));
  if (!create) throw std::runtime_error("the PCL baseline is not available: " + why);
  return std::unique_ptr<PclBaseline>(create(cloud));
}

std::unique_ptr<Open3dBaseline> make_open3d_baseline(const core::OrganizedCloud& cloud, int threads,
                                                     std::string& why) {
#if KINSIM_OPEN3D_BASELINE
  using Create = Open3dBaseline* (*)(const core::OrganizedCloud&, int);
  const auto create =
      reinterpret_cast<Create>(baseline_entry("open3d", "kinsim_open3d_baseline_create", why));
  if (!create) return nullptr;
  return std::unique_ptr<Open3dBaseline>(create(cloud, threads));
#else
  (void)cloud, (void)threads;
  why = "Open3D was not built (CMake did not find Open3D; install libopen3d-dev and reconfigure)";
  return nullptr;
#endif
}

}  // namespace kinsim::harness
