#include "harness/validation/motion_validation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/stopwatch.hpp"
#include "core/motion/motion_normals.hpp"
#include "harness/frame_cloud.hpp"

namespace kinsim::harness {

namespace {

double ratio(std::int64_t a, std::int64_t b) {
  return b > 0 ? double(a) / double(b) : std::nan("");
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

MotionFrameFigures compare(const Frame& prev, const Frame& cur, const core::MotionResult& d) {
  MotionFrameFigures f;
  f.frame = cur.index;
  f.regions = int(d.regions.size());
  for (std::size_t i = 0; i < cur.size(); ++i) {
    const bool gt = cur.motion[i] != 0;
    const bool seen = !std::isnan(prev.depth[i]) || !std::isnan(cur.depth[i]);
    const bool hit = d.mask[i] != 0;
    f.ground_truth += gt;
    f.observable += gt && seen;
    f.detected += hit;
    f.true_positive += hit && gt;
    f.false_positive += hit && !gt;
    f.false_negative += gt && seen && !hit;
  }
  return f;
}

}  // namespace

double MotionValidation::precision() const {
  return ratio(total.true_positive, total.true_positive + total.false_positive);
}
double MotionValidation::recall() const {
  return ratio(total.true_positive, total.observable);
}
double MotionValidation::recall_all() const {
  return ratio(total.true_positive, total.ground_truth);
}

MotionValidation validate_motion(SequenceRenderer& renderer, const MotionValidationOptions& options,
                                 const MotionFrameSink& sink) {
  const SceneSpec& spec = renderer.spec();
  core::MotionOptions motion = options.motion;
  motion.threads = options.threads;
  core::NormalOptions normal_options = options.normals;
  normal_options.threads = options.threads;
  core::MotionDetector detector(motion);

  MotionValidation v;
  v.scene = spec.file;
  v.sensor = spec.sensor.name;
  v.noise = noise_name(spec.noise);
  v.frames = spec.frames;
  Frame frames[2];
  core::OrganizedCloud clouds[2];
  core::NormalCloud normals[2];
  core::MotionResult detection;
  std::vector<double> normal_ms, motion_ms;
  for (int i = 0; i < spec.frames; ++i) {
    const int c = i % 2, p = 1 - c;
    renderer.render(i, frames[c]);
    to_organized_cloud(frames[c], clouds[c]);
    Stopwatch sw;
    normals[c] = normal_options.method == core::NormalMethod::kFast
                     ? core::estimate_motion_normals(clouds[c], normal_options)
                     : core::estimate_normals(clouds[c], normal_options);
    normal_ms.push_back(sw.millis());
    if (i == 0) {
      if (sink) sink(frames[c], normals[c], nullptr);
      continue;
    }
    sw.restart();
    detector.detect(clouds[p], normals[p], clouds[c], normals[c], detection);
    motion_ms.push_back(sw.millis());
    const MotionFrameFigures f = compare(frames[p], frames[c], detection);
    v.pairs.push_back(f);
    v.total.ground_truth += f.ground_truth;
    v.total.observable += f.observable;
    v.total.detected += f.detected;
    v.total.true_positive += f.true_positive;
    v.total.false_positive += f.false_positive;
    v.total.false_negative += f.false_negative;
    v.total.regions += f.regions;
    if (sink) sink(frames[c], normals[c], &detection);
  }
  v.total.frame = int(v.pairs.size());
  v.normals_ms = median(normal_ms);
  v.motion_ms = median(motion_ms);
  return v;
}

}  // namespace kinsim::harness
