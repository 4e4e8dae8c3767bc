#include <exception>
#include <filesystem>
#include <sstream>

#include "harness/tools/cloud_tools.hpp"
#include "harness/usage.hpp"

namespace kinsim::harness {

core::PcdCloud read_input_cloud(const std::string& path) {
  if (!std::filesystem::exists(path)) throw UsageError(path + ": no such file");
  try {
    return core::read_pcd(path);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
}

void check_unorganized_size(const core::PcdCloud& pcd, const std::string& path,
                            const std::string& what) {
  if (pcd.height > 1 || pcd.points.size() <= kMaxUnorganizedPoints) return;
  std::ostringstream msg;
  msg << path << ": unorganized cloud of " << pcd.points.size() << " points; " << what
      << " support at most " << kMaxUnorganizedPoints << " unorganized points";
  throw UsageError(msg.str());
}

}  // namespace kinsim::harness
