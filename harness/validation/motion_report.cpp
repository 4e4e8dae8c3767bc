/// The motion validation's report and run: `kinsim validate-motion`'s report.json, pictures and
/// printed table.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "harness/motion_run_options.hpp"
#include "harness/pictures/motion_pictures.hpp"
#include "harness/scene_overrides.hpp"
#include "harness/usage.hpp"
#include "harness/validation/motion_validation.hpp"
#include "render/io/png_io.hpp"

namespace kinsim::harness {

namespace {

using nlohmann::json;

/// The targets, over the whole sequence.
constexpr double kMinPrecision = 0.95;
constexpr double kMinRecall = 0.90;

json num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json figures_json(const MotionFrameFigures& f) {
  return {{"ground_truth", f.ground_truth},
          {"observable", f.observable},
          {"detected", f.detected},
          {"true_positive", f.true_positive},
          {"false_positive", f.false_positive},
          {"false_negative", f.false_negative},
          {"regions", f.regions}};
}

/// The pair with the lowest precision and the one with the lowest recall (pairs whose figure is
/// undefined, with nothing detected or nothing observable, are skipped).
struct WorstPairs {
  const MotionFrameFigures* precision = nullptr;
  const MotionFrameFigures* recall = nullptr;
  double precision_value = 1, recall_value = 1;
};

WorstPairs worst_pairs(const MotionValidation& v) {
  WorstPairs w;
  for (const MotionFrameFigures& f : v.pairs) {
    if (f.detected > 0) {
      const double p = double(f.true_positive) / double(f.detected);
      if (!w.precision || p < w.precision_value) w.precision = &f, w.precision_value = p;
    }
    if (f.observable > 0) {
      const double r = double(f.true_positive) / double(f.observable);
      if (!w.recall || r < w.recall_value) w.recall = &f, w.recall_value = r;
    }
  }
  return w;
}

}  // namespace

nlohmann::json motion_validation_report(const MotionValidation& v, const MotionRunOptions& o) {
  const bool precision_ok = v.precision() >= kMinPrecision;
  const bool recall_ok = v.recall() >= kMinRecall;
  json j;
  j["all_criteria_met"] = precision_ok && recall_ok;
  j["criteria"] = json::array({{{"name", "precision"},
                                {"measured", num(v.precision())},
                                {"minimum", kMinPrecision},
                                {"passed", precision_ok}},
                               {{"name", "recall"},
                                {"measured", num(v.recall())},
                                {"minimum", kMinRecall},
                                {"passed", recall_ok}}});
  j["definitions"] = {
      {"ground_truth",
       "pixels of frame i (i >= 1) whose ground-truth motion flags "
       "(kMovedHere | kMovedAway: the surface seen now, or seen in frame i-1, "
       "moved between frames i-1 and i) are non-zero"},
      {"observable", "ground-truth pixels with a depth return in frame i-1 or frame i"},
      {"precision", "true_positive / detected, summed over every frame pair"},
      {"recall", "true_positive / observable, summed over every frame pair"},
      {"recall_all", "true_positive / ground_truth (unobservable pixels count as missed)"},
      {"worst_pair",
       "the frame pair with the lowest precision, and the one with the lowest "
       "recall, and their values"}};
  j["scene"] = v.scene;
  j["sensor"] = v.sensor;
  j["noise"] = v.noise;
  j["frames"] = v.frames;
  j["options"] = o.json();
  j["precision"] = num(v.precision());
  j["recall"] = num(v.recall());
  j["recall_all"] = num(v.recall_all());
  j["total"] = figures_json(v.total);
  const WorstPairs w = worst_pairs(v);
  j["worst_pair"] = {
      {"precision", w.precision ? json{{"frame", w.precision->frame}, {"value", w.precision_value}}
                                : json(nullptr)},
      {"recall",
       w.recall ? json{{"frame", w.recall->frame}, {"value", w.recall_value}} : json(nullptr)}};
  json pairs = json::array();
  for (const MotionFrameFigures& f : v.pairs) {
    json p = figures_json(f);
    p["frame"] = f.frame;
    pairs.push_back(p);
  }
  j["pairs"] = pairs;
  return j;
}

MotionValidation validate_motion(const SceneSpec& spec, const MotionRunOptions& cli, int threads,
                                 const MotionFrameSink& sink) {
  MotionValidationOptions options;
  options.motion = cli.motion;
  options.normals = cli.normal_options(threads);
  options.threads = threads;
  SequenceRenderer renderer(spec, RenderOptions{threads});
  return validate_motion(renderer, options, sink);
}

void run_validate_motion(const ValidateMotionOptions& a) {
  a.options.validate();
  if (a.threads < 0) throw UsageError("--threads must be >= 0");
  const SceneSpec spec = a.scene.load();
  const std::filesystem::path dir(a.out);
  const float near = float(spec.sensor.min_range), far = float(spec.sensor.max_range);
  MotionFrameSink sink;
  if (a.pictures)
    sink = [&](const Frame& f, const core::NormalCloud& n, const core::MotionResult* d) {
      char name[16];
      std::snprintf(name, sizeof name, "%06d.png", f.index);
      const Picture normals = normals_picture(n.normals, f.width(), f.height());
      write_png_rgb8(dir / "normals" / name, normals.width, normals.height, normals.rgb.data());
      if (!d) return;
      const Picture p =
          motion_truth_picture(f.depth, d->mask, f.motion, f.width(), f.height(), near, far);
      write_png_rgb8(dir / "detected" / name, p.width, p.height, p.rgb.data());
    };
  const MotionValidation v = validate_motion(spec, a.options, a.threads, sink);

  const json report = motion_validation_report(v, a.options);
  const std::string text = report.dump(2) + "\n";
  write_file_atomic(dir / "report.json", text);
  if (!a.golden.empty()) write_file_atomic(a.golden, text);

  std::printf("frame  ground truth  observable  detected    TP      FP      FN  regions\n");
  for (const MotionFrameFigures& f : v.pairs)
    std::printf("%5d  %12lld  %10lld  %8lld  %6lld  %6lld  %6lld  %7d\n", f.frame,
                (long long)f.ground_truth, (long long)f.observable, (long long)f.detected,
                (long long)f.true_positive, (long long)f.false_positive,
                (long long)f.false_negative, f.regions);
  std::printf("\n%s, %s, noise %s, %d frames:\n", v.scene.c_str(), v.sensor.c_str(),
              v.noise.c_str(), v.frames);
  std::printf("  precision %.4f (>= %.2f)  recall %.4f (>= %.2f)  recall incl. unobservable %.4f\n",
              v.precision(), kMinPrecision, v.recall(), kMinRecall, v.recall_all());
  const WorstPairs w = worst_pairs(v);
  if (w.precision && w.recall)
    std::printf("  worst pair: precision %.4f (frame %d), recall %.4f (frame %d)\n",
                w.precision_value, w.precision->frame, w.recall_value, w.recall->frame);
  std::printf("  median per frame: normals %.2f ms, motion detection %.2f ms (not a benchmark)\n",
              v.normals_ms, v.motion_ms);
  std::printf("  report: %s/report.json\n", a.out.c_str());
  if (!report["all_criteria_met"].get<bool>())
    throw std::runtime_error("validate-motion: precision or recall below target (see " + a.out +
                             "/report.json)");
}

}  // namespace kinsim::harness
