#include "harness/vfh_model_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/usage.hpp"

namespace kinsim::harness {

recognition::VfhRecognizer load_vfh_model(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw UsageError(path + ": no such model file (make one with kinsim train)");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) throw UsageError(path + ": cannot read");
  try {
    return recognition::VfhRecognizer::deserialize(bytes.str());
  } catch (const std::exception& e) {
    throw UsageError(path + ": " + e.what());
  }
}

core::PcdCloud load_query_cloud(const std::string& path) {
  if (!std::filesystem::exists(path)) throw UsageError(path + ": no such file");
  try {
    return core::read_pcd(path);
  } catch (const std::exception& e) {
    throw UsageError(e.what());
  }
}

core::VfhSignature query_signature(const recognition::VfhRecognizer& model,
                                   const std::vector<Eigen::Vector3f>& points,
                                   const Eigen::Vector3f& viewpoint, const std::string& what,
                                   int threads) {
  recognition::ObjectVfhOptions options = model.descriptor();
  options.viewpoint = viewpoint;
  options.threads = threads;
  try {
    return recognition::object_vfh(points, options);
  } catch (const std::invalid_argument& e) {
    throw UsageError(what + ": " + e.what());
  }
}

}  // namespace kinsim::harness
