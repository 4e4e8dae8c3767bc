/// The list of golden cases: each family adds its own.

#include "harness/golden/golden_case.hpp"

namespace kinsim::harness {

std::vector<GoldenCase> golden_cases() {
  std::vector<GoldenCase> all;
  for (auto family : {frame_hash_cases, descriptor_cases, noise_validation_cases,
                      motion_detection_cases, experiment_cases})
    for (GoldenCase& c : family()) all.push_back(std::move(c));
  return all;
}

}  // namespace kinsim::harness
