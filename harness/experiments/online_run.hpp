#pragma once
/// One online sequence through the virtual Kinect and the OnlinePipeline: per frame the render
/// (ray cast and noise) and the perception stages timed apart, and whether the moving shape
/// was given its class. Shared by `kinsim experiment online`, `kinsim bench pipeline` and the
/// demo.

#include <functional>
#include <vector>

#include "recognition/online/online_pipeline.hpp"
#include "render/frame/frame.hpp"
#include "render/scene/scene_spec.hpp"

namespace kinsim::harness {

struct OnlineFrameTimes {
  double render = 0;  ///< ms: ray cast (SequenceRenderer::render without the noise)
  double noise = 0;   ///< ms: the noise model
  recognition::OnlineStageTimes perception;
};

struct OnlineRun {
  std::vector<OnlineFrameTimes> frames;  ///< every frame after the first (which primes)
  int found = 0;                         ///< frames in which a moving shape was classified
  int correct = 0;                       ///< ... and given the expected class
  std::vector<int> frame_labels;         ///< per frame after the first: class or -1
};

using OnlineFrameCallback = std::function<void(const Frame&, const recognition::OnlinePipeline&)>;

/// Renders and processes every frame of `spec`; `expected` is the class index of its moving
/// shape. `on_frame` (optional) sees each frame after its processing.
OnlineRun run_online_sequence(const SceneSpec& spec, int expected,
                              const recognition::SvmClassifier& classifier, int classes,
                              const recognition::OnlinePipelineOptions& options,
                              const OnlineFrameCallback& on_frame = {});

double median_ms(std::vector<double> v);

}  // namespace kinsim::harness
