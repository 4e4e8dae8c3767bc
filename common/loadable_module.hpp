#pragma once
/// kinsim's optional parts with heavy dependencies (the benchmark's PCL and Open3D baselines,
/// the rosbag writer) are shared modules loaded with dlopen when first needed, so that no other
/// command loads their libraries at process start. This is where such a module is looked for
/// and how its entry point is found.

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace kinsim {

/// The folders a module may be in, in order: $`env_var` when set, then beside the running
/// executable (the build tree's kinsim) and in its prefix's `install_dir` (an installed kinsim,
/// wherever its prefix was moved).
inline std::vector<std::filesystem::path> module_dirs(const char* env_var,
                                                      const std::string& install_dir) {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv(env_var); env && *env) dirs.emplace_back(env);
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(exe.parent_path());
    dirs.push_back(exe.parent_path().parent_path() / install_dir);
  }
  return dirs;
}

struct ModuleEntry {
  void* entry = nullptr;  ///< the symbol's address, or null
  bool found = false;     ///< a file of that name exists in one of the folders
  std::string why;        ///< with a null entry: what went wrong
};

/// The entry point `symbol` of the first `file` found in `dirs`. A loaded module is never
/// closed: its code and its libraries' static state live until the process ends.
inline ModuleEntry module_entry(const std::vector<std::filesystem::path>& dirs,
                                const std::string& file, const char* symbol) {
  ModuleEntry m;
  for (const std::filesystem::path& dir : dirs) {
    const std::filesystem::path path = dir / file;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) continue;
    m.found = true;
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* error = ::dlerror();
      m.why = path.string() + ": " + (error ? error : "cannot be loaded");
      return m;
    }
    m.entry = ::dlsym(handle, symbol);
    if (!m.entry) m.why = path.string() + ": no " + symbol;
    return m;
  }
  m.why = file + " not found";
  return m;
}

}  // namespace kinsim
