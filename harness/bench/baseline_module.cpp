#include "harness/bench/baseline_module.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "harness/bench/open3d_baseline.hpp"
#include "harness/bench/pcl_baseline.hpp"

namespace kinsim::harness {

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> module_dirs() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("KINSIM_BASELINE_DIR"); env && *env) dirs.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(exe.parent_path());
    dirs.push_back(exe.parent_path().parent_path() / KINSIM_MODULE_INSTALL_DIR);
  }
  return dirs;
}

}  // namespace

void* baseline_entry(const std::string& name, const char* symbol, std::string& why) {
  const std::string file = "kinsim_" + name + "_baseline.so";
  why.clear();
  for (const fs::path& dir : module_dirs()) {
    const fs::path path = dir / file;
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* error = ::dlerror();
      why = error ? error : (path.string() + ": cannot be loaded");
      return nullptr;
    }
    if (void* entry = ::dlsym(handle, symbol)) return entry;
    why = path.string() + ": no " + symbol;
    return nullptr;
  }
  why = file + " not found beside the kinsim executable";
  return nullptr;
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
