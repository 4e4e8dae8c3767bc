/// kinsim experiment online: Bedkowski's moving-shape system end to end on default-scene-like
/// sequences (a ball, a cylinder, a cone, a torus moving in front of the wall): render with
/// noise → normals → motion region → up to 64 PFH/FPFH in it → per-point SVM → the object's
/// class by majority. Frame rates at QVGA and VGA count the perception stages; the rates with
/// rendering (ray cast and noise) are reported beside them.

#include <cstdio>

#include "common/parallel.hpp"
#include "common/stopwatch.hpp"
#include "harness/experiments/experiment.hpp"
#include "harness/experiments/online_run.hpp"
#include "harness/experiments/online_sequences.hpp"
#include "harness/experiments/shapes/shape_classifiers.hpp"
#include "harness/experiments/shapes/shape_truth.hpp"

namespace kinsim::harness {

namespace {

int class_index(const std::string& name) {
  const auto& names = shape_class_names();
  return int(std::find(names.begin(), names.end(), name) - names.begin());
}

}  // namespace

ExperimentResult run_online_experiment(const ExperimentOptions& o) {
  Stopwatch clock;
  const recognition::OnlinePipelineOptions options = default_online_options(o.threads);
  const int classes = int(shape_class_names().size());
  const std::vector<OnlineSequence> sequences = online_sequences(o.full ? 90 : 30);
  ExperimentResult r;
  std::string table =
      "| sensor | sequence | frames | found | correct | perception ms | fps | fps with "
      "render |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
  char line[512];
  for (const std::string sensor : {"kinect-qvga", "kinect-vga"}) {
    // Each resolution's classifier learns from its own features (VGA windows hold four times
    // the neighbours, with other noise).
    const recognition::SvmClassifier svm =
        train_online_classifier(options, o.threads, false, *SensorModel::preset(sensor));
    if (o.progress)
      std::fprintf(stderr, "online: %s classifier trained (%zu support vectors), %.1f s\n",
                   sensor.c_str(), svm.support_vectors(), clock.seconds());
    r.details["support_vectors"][sensor] = svm.support_vectors();
    std::vector<double> perception, with_render;
    nlohmann::json stages = nlohmann::json::object();
    std::vector<double> normals, motion, features, classify, render, noise;
    int frames = 0, correct = 0;
    for (const OnlineSequence& s : sequences) {
      const OnlineRun run = run_online_sequence(online_scene(s, sensor), class_index(s.shape_class),
                                                svm, classes, options);
      std::vector<double> seq_perception;
      for (const OnlineFrameTimes& t : run.frames) {
        seq_perception.push_back(t.perception.total());
        perception.push_back(t.perception.total());
        with_render.push_back(t.perception.total() + t.render + t.noise);
        normals.push_back(t.perception.normals), motion.push_back(t.perception.motion);
        features.push_back(t.perception.features), classify.push_back(t.perception.classify);
        render.push_back(t.render), noise.push_back(t.noise);
      }
      frames += int(run.frames.size());
      correct += run.correct;
      const double ms = median_ms(seq_perception);
      std::snprintf(line, sizeof line, "| %s | %s | %zu | %d | %d | %.2f | %.1f | |\n",
                    sensor.c_str(), s.name.c_str(), run.frames.size(), run.found, run.correct, ms,
                    1000 / ms);
      table += line;
      r.details["sequences"][sensor][s.name] = {{"frames", run.frames.size()},
                                                {"found", run.found},
                                                {"correct", run.correct},
                                                {"labels", run.frame_labels},
                                                {"perception_ms_median", ms}};
      if (o.progress)
        std::fprintf(stderr, "online: %s %s: %d of %zu frames correct, %.1f s\n", sensor.c_str(),
                     s.name.c_str(), run.correct, run.frames.size(), clock.seconds());
    }
    const std::string key = sensor == "kinect-qvga" ? "qvga" : "vga";
    const double fps = 1000 / median_ms(perception), fps_render = 1000 / median_ms(with_render);
    r.metrics["fps_" + key] = fps;
    r.metrics["fps_with_render_" + key] = fps_render;
    r.metrics["classification_rate_" + key] = double(correct) / double(frames);
    r.details["stage_ms_median"][sensor] = {
        {"render", median_ms(render)},     {"noise", median_ms(noise)},
        {"normals", median_ms(normals)},   {"motion", median_ms(motion)},
        {"features", median_ms(features)}, {"classify", median_ms(classify)}};
    std::snprintf(line, sizeof line, "| %s | all | %d | | %d | %.2f | %.1f | %.1f |\n",
                  sensor.c_str(), frames, correct, median_ms(perception), fps, fps_render);
    table += line;
  }
  r.metrics["classification_rate"] = 0.5 * (r.metrics["classification_rate_qvga"].get<double>() +
                                            r.metrics["classification_rate_vga"].get<double>());
  r.targets["fps_qvga"] = 30.0;
  r.met = r.metrics["fps_qvga"].get<double>() >= 30.0;
  r.details["threads"] = resolve_threads(o.threads);
  r.details["timed"] =
      "fps: normals + motion + descriptors + classification per frame (median); "
      "with render: plus ray cast and noise";
  r.markdown =
      "Moving shapes in front of the wall; a frame is correct when its largest moving "
      "region is given the shape's class (majority of up to 64 per-point SVM labels). "
      "Bedkowski reached 2-10 fps on a GPU; target >= 30 fps at QVGA on " +
      std::to_string(resolve_threads(o.threads)) + " threads.\n\n" + table;
  return r;
}

}  // namespace kinsim::harness
