#include "harness/experiments/online_run.hpp"

#include <algorithm>

#include "common/stopwatch.hpp"
#include "harness/frame_cloud.hpp"
#include "render/sequence/sequence_renderer.hpp"

namespace kinsim::harness {

double median_ms(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

OnlineRun run_online_sequence(const SceneSpec& spec, int expected,
                              const recognition::SvmClassifier& classifier, int classes,
                              const recognition::OnlinePipelineOptions& options,
                              const OnlineFrameCallback& on_frame) {
  SequenceRenderer renderer(spec, RenderOptions{options.threads});
  recognition::OnlinePipeline pipeline(classifier, classes, options);
  OnlineRun run;
  Frame frame;
  core::OrganizedCloud cloud;
  for (int i = 0; i < spec.frames; ++i) {
    Stopwatch sw;
    renderer.render(i, frame);
    const double render_and_noise = sw.millis();
    const NoiseStageTimes& n = renderer.noise().last_stage_times();
    const double noise = spec.noise.enabled() ? n.lateral + n.shadow + n.window + n.per_pixel : 0;
    to_organized_cloud(frame, cloud);
    const recognition::OnlineDetection& d = pipeline.process(cloud);
    if (i > 0) {
      run.frames.push_back({render_and_noise - noise, noise, pipeline.times()});
      run.frame_labels.push_back(d.found ? d.label : -1);
      run.found += d.found;
      run.correct += d.found && d.label == expected;
    }
    if (on_frame) on_frame(frame, pipeline);
  }
  return run;
}

}  // namespace kinsim::harness
