/// Motion detection's precision and recall on the default sequence as a golden case:
/// `kinsim validate-motion`'s report against golden/motion_detection.json with the rule of
/// tests/harness/validate_motion_test.cpp: the same detector parameters, precision and recall
/// within 0.01, pixel counts within 1% (float differences between CPUs and Embree code paths
/// move a few pixels across thresholds; a frame pair's small counts get 20 pixels of slack).

#include <stdexcept>

#include "harness/golden/golden_case.hpp"
#include "harness/scene_overrides.hpp"
#include "harness/validation/motion_validation.hpp"

namespace kinsim::harness {

std::vector<GoldenCase> motion_detection_cases() {
  GoldenCase c;
  c.name = "motion_detection";
  c.file = "motion_detection.json";
  c.fast = false;
  c.what =
      "motion detection precision/recall on scenes/default.yaml with its own (kinect) noise "
      "(validate-motion)";
  c.compute = [](const GoldenRun& r) {
    const MotionRunOptions options;
    const SceneOverrides scene;
    const nlohmann::json report =
        motion_validation_report(validate_motion(scene.load(), options, r.threads), options);
    if (!report["all_criteria_met"].get<bool>())
      throw std::runtime_error("validate-motion: precision or recall below target");
    return report;
  };
  c.compare = [](const nlohmann::json& golden, const nlohmann::json& now) {
    CompareRule rule = exact_rule();
    rule.tolerance = [](const std::string& path) -> std::optional<Tolerance> {
      if (path.rfind("options", 0) == 0) return std::nullopt;  // parameters: equal
      if (path == "precision" || path == "recall" || path == "recall_all" ||
          path.rfind("criteria", 0) == 0 || path.rfind("worst_pair", 0) == 0)
        return Tolerance{0.0, 0.01};
      if (path.rfind("pairs", 0) == 0) return Tolerance{0.01, 20.0};
      return Tolerance{0.01, 0.0};  // summed counts, frames
    };
    return first_difference(golden, now, rule);
  };
  return {c};
}

}  // namespace kinsim::harness
