#include "core/cloud/organized_cloud.hpp"

#include <algorithm>

namespace kinsim::core {

std::size_t OrganizedCloud::valid_count() const {
  return static_cast<std::size_t>(std::count_if(
      points.begin(), points.end(), [](const Eigen::Vector3f& p) { return p.allFinite(); }));
}

}  // namespace kinsim::core
