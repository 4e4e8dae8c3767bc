#include <stdexcept>
#include <string>
#include <vector>

#include "common/loadable_module.hpp"
#include "render/sequence/bag_recorder.hpp"

namespace kinsim {

namespace {

/// Where kinsim_rosbag.so may be: $KINSIM_MODULE_DIR, beside the running executable and in its
/// prefix's lib/kinsim, then the folders CMake put it in, for other programs that link the
/// library (tests, the Python module).
std::vector<std::filesystem::path> bag_module_dirs() {
  std::vector<std::filesystem::path> dirs =
      module_dirs("KINSIM_MODULE_DIR", KINSIM_MODULE_INSTALL_DIR);
  dirs.emplace_back(KINSIM_MODULE_INSTALL_PATH);
  dirs.emplace_back(KINSIM_MODULE_BUILD_PATH);
  return dirs;
}

}  // namespace

OpenBagRecorder load_bag_module() {
  const ModuleEntry m = module_entry(bag_module_dirs(), kBagModuleFile, kBagRecorderEntry);
  if (m.entry) return reinterpret_cast<OpenBagRecorder>(m.entry);
  if (m.found) throw std::runtime_error("the rosbag layout cannot load " + m.why);
  throw std::runtime_error(std::string("the rosbag layout needs ") + kBagModuleFile +
                           ", found neither beside the kinsim executable nor in " +
                           KINSIM_MODULE_INSTALL_PATH + " (set KINSIM_MODULE_DIR to its folder)");
}

}  // namespace kinsim
