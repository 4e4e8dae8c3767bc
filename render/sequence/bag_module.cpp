#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/sequence/bag_recorder.hpp"

namespace kinsim {

namespace {

namespace fs = std::filesystem;

/// Where kinsim_rosbag.so may be: an explicit folder first, then beside the running executable
/// (the build tree's kinsim) and in its prefix's lib/kinsim (an installed kinsim, wherever the
/// prefix was moved), then the folders CMake put it in, for other programs that link the
/// library (tests, the Python module).
std::vector<fs::path> module_dirs() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("KINSIM_MODULE_DIR"); env && *env) dirs.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(exe.parent_path());
    dirs.push_back(exe.parent_path().parent_path() / KINSIM_MODULE_INSTALL_DIR);
  }
  dirs.emplace_back(KINSIM_MODULE_INSTALL_PATH);
  dirs.emplace_back(KINSIM_MODULE_BUILD_PATH);
  return dirs;
}

}  // namespace

OpenBagRecorder load_bag_module() {
  for (const fs::path& dir : module_dirs()) {
    const fs::path path = dir / kBagModuleFile;
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    // Never closed: the recorder's code and ROS's static state live until the process ends.
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* error = ::dlerror();
      throw std::runtime_error("the rosbag layout cannot load " + path.string() + ": " +
                               (error ? error : "unknown error"));
    }
    if (void* entry = ::dlsym(handle, kBagRecorderEntry))
      return reinterpret_cast<OpenBagRecorder>(entry);
    throw std::runtime_error(path.string() + ": no " + kBagRecorderEntry);
  }
  throw std::runtime_error(std::string("the rosbag layout needs ") + kBagModuleFile +
                           ", found neither beside the kinsim executable nor in " +
                           KINSIM_MODULE_INSTALL_PATH + " (set KINSIM_MODULE_DIR to its folder)");
}

}  // namespace kinsim
