/// kinsim bench pipeline: the online moving-shape system's stages per frame (ray cast, noise,
/// normals, motion, descriptors, classification) on the moving-ball sequence, at VGA and QVGA,
/// medians over the sequence's frames.

#include <cstdio>

#include "common/parallel.hpp"
#include "common/stopwatch.hpp"
#include "harness/bench/bench.hpp"
#include "harness/experiments/online_run.hpp"
#include "harness/experiments/online_sequences.hpp"
#include "harness/experiments/shapes/shape_classifiers.hpp"
#include "harness/experiments/shapes/shape_truth.hpp"

namespace kinsim::harness {

nlohmann::json bench_pipeline(const BenchOptions& o) {
  const std::vector<std::string> sensors =
      o.sensor.empty() ? std::vector<std::string>{"kinect-vga", "kinect-qvga"}
                       : std::vector<std::string>{o.sensor};
  const recognition::OnlinePipelineOptions options = default_online_options(o.threads);
  const int classes = int(shape_class_names().size());
  const OnlineSequence ball = online_sequences(std::max(o.frames, 20) + 1).front();
  nlohmann::json out;
  std::printf("%-12s %8s %8s %8s %8s %8s %8s %8s %10s %8s\n", "sensor", "render", "noise",
              "normals", "motion", "pfh", "classify", "percept", "fps(perc)", "fps(all)");
  for (const std::string& name : sensors) {
    Stopwatch training;
    const recognition::SvmClassifier svm =
        train_online_classifier(options, o.threads, o.quick_classifier, *SensorModel::preset(name));
    const double training_s = training.seconds();
    const OnlineRun run = run_online_sequence(online_scene(ball, name), 4, svm, classes, options);
    std::vector<double> render, noise, normals, motion, features, classify, perception, all;
    for (const OnlineFrameTimes& t : run.frames) {
      render.push_back(t.render), noise.push_back(t.noise);
      normals.push_back(t.perception.normals), motion.push_back(t.perception.motion);
      features.push_back(t.perception.features), classify.push_back(t.perception.classify);
      perception.push_back(t.perception.total());
      all.push_back(t.perception.total() + t.render + t.noise);
    }
    const double p = median_ms(perception), a = median_ms(all);
    std::printf("%-12s %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %10.1f %8.1f\n", name.c_str(),
                median_ms(render), median_ms(noise), median_ms(normals), median_ms(motion),
                median_ms(features), median_ms(classify), p, 1000 / p, 1000 / a);
    out[name] = {{"render_ms", median_ms(render)},
                 {"noise_ms", median_ms(noise)},
                 {"normals_ms", median_ms(normals)},
                 {"motion_ms", median_ms(motion)},
                 {"pfh_ms", median_ms(features)},
                 {"classify_ms", median_ms(classify)},
                 {"perception_ms", p},
                 {"total_ms", a},
                 {"fps_perception", 1000 / p},
                 {"fps_with_render", 1000 / a},
                 {"frames_timed", run.frames.size()},
                 {"frames_classified_sphere", run.correct},
                 {"threads", resolve_threads(o.threads)},
                 {"signatures", options.max_signatures},
                 {"descriptor", recognition::point_feature_name(options.features.kind)},
                 {"radius_m", options.features.radius},
                 {"classifier", o.quick_classifier ? "quick (the demo's)" : "online system's"},
                 {"classifier_training_s", training_s},
                 {"support_vectors", svm.support_vectors()}};
  }
  return out;
}

}  // namespace kinsim::harness
