#pragma once
/// kinsim validate-motion: motion detection on a rendered sequence, pixel by pixel against the
/// renderer's ground-truth motion mask.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/motion/motion_detection.hpp"
#include "core/normals/normal_estimation.hpp"
#include "harness/motion_run_options.hpp"
#include "harness/scene_overrides.hpp"
#include "render/frame/frame.hpp"
#include "render/sequence/sequence_renderer.hpp"

namespace kinsim::harness {

struct MotionValidationOptions {
  core::MotionOptions motion;
  /// Normals estimated from the (noisy) points of each frame, as a real sensor's cloud gives
  /// them: the renderer's geometric normals would be knowledge no sensor has. The fast method
  /// goes through estimate_motion_normals (border filled).
  core::NormalOptions normals;
  int threads = 0;
};

/// Pixel counts of one frame pair (previous frame index - 1, current frame index).
/// Ground truth: pixels whose motion flags (kMovedHere | kMovedAway) are non-zero. Observable:
/// of those, the ones with a return in at least one of the two frames; where neither frame
/// has a return there is nothing to measure.
struct MotionFrameFigures {
  int frame = 0;
  std::int64_t ground_truth = 0, observable = 0, detected = 0;
  std::int64_t true_positive = 0, false_positive = 0, false_negative = 0;  ///< of observable
  int regions = 0;
};

struct MotionValidation {
  std::string scene, sensor, noise;
  int frames = 0;
  std::vector<MotionFrameFigures> pairs;  ///< frames 1 .. frames - 1
  MotionFrameFigures total;               ///< summed over the pairs (frame = pair count)
  double precision() const;               ///< TP / (TP + FP)
  double recall() const;                  ///< TP / observable ground truth
  double recall_all() const;              ///< TP / all ground truth
  double normals_ms = 0, motion_ms = 0;   ///< medians per frame (informative, not golden)
};

/// What the demo draws: every frame with its estimated normals, and from frame 1 on the
/// detection against the previous frame.
using MotionFrameSink = std::function<void(const Frame& frame, const core::NormalCloud& normals,
                                           const core::MotionResult* detection)>;

/// Renders the renderer's sequence and runs normals and motion detection on every frame.
MotionValidation validate_motion(SequenceRenderer& renderer, const MotionValidationOptions& options,
                                 const MotionFrameSink& sink = {});

/// `kinsim validate-motion`'s run: `spec` rendered with the detector and normals of `cli`.
MotionValidation validate_motion(const SceneSpec& spec, const MotionRunOptions& cli, int threads,
                                 const MotionFrameSink& sink = {});

/// report.json of `kinsim validate-motion` (and golden/motion_detection.json): the criteria
/// (precision >= 0.95, recall >= 0.90), definitions, parameters and the counts of every pair.
nlohmann::json motion_validation_report(const MotionValidation& validation,
                                        const MotionRunOptions& cli);

/// `kinsim validate-motion`: the scene, the detector and where the report goes.
struct ValidateMotionOptions {
  SceneOverrides scene;
  MotionRunOptions options;
  std::string out = "out/validate-motion";
  std::string golden;     ///< also write report.json here
  bool pictures = false;  ///< also OUT/detected/N.png and OUT/normals/N.png
  int threads = 0;
};

/// Validates, writes OUT/report.json (and the pictures), prints the table; throws when precision
/// or recall misses its target.
void run_validate_motion(const ValidateMotionOptions& options);

}  // namespace kinsim::harness
