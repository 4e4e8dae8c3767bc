/// The noise model's validation figures as a golden case: `kinsim validate-noise`'s report,
/// every number within 1% of golden/noise_validation.json (the rule
/// tests/noise/validate_noise_test.cpp applies to the criteria): the seed is fixed, so the
/// frames are the same, and 1% absorbs float differences between CPUs and Embree code paths.

#include <stdexcept>

#include "harness/golden/golden_case.hpp"
#include "harness/validation/noise_validation.hpp"

namespace kinsim::harness {

std::vector<GoldenCase> noise_validation_cases() {
  GoldenCase c;
  c.name = "noise_validation";
  c.file = "noise_validation.json";
  c.fast = false;
  c.what = "Kinect noise model against the literature and a real frame (validate-noise)";
  c.compute = [](const GoldenRun& r) {
    const NoiseValidation v = validate_noise(r.threads);
    if (!v.all_passed()) throw std::runtime_error("validate-noise: criteria not met");
    return noise_validation_report(v);
  };
  c.compare = [](const nlohmann::json& golden, const nlohmann::json& now) {
    return first_difference(golden, now, tolerance_rule({0.01, 1e-9}));
  };
  return {c};
}

}  // namespace kinsim::harness
