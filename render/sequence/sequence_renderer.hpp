#pragma once
/// The render pipeline's entry point: scene -> world -> Embree -> (noise) -> Frame, with the
/// ground-truth motion that a sequence implies.

#include <memory>
#include <string>
#include <vector>

#include "render/cast/caster.hpp"
#include "render/frame/frame.hpp"
#include "render/noise/noise_model.hpp"
#include "render/scene/scene_spec.hpp"
#include "render/scene/world.hpp"

namespace kinsim {

struct RenderOptions {
  int threads = 0;  ///< 0: all hardware threads
  CastStrategy strategy = CastStrategy::kInstanced;
};

class SequenceRenderer {
 public:
  /// Builds the world (loading meshes) and the Embree scene; throws SceneError.
  explicit SequenceRenderer(SceneSpec spec, RenderOptions options = {});
  ~SequenceRenderer();

  const SceneSpec& spec() const { return spec_; }
  const World& world() const { return world_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  Caster& caster() { return *caster_; }
  const NoiseModel& noise() const { return noise_; }

  /// Renders frame `index` (0-based). Output depends only on the scene, the seed and the
  /// index: frames can be rendered in any order, on any number of threads.
  Frame render(int index);
  /// The same into `frame`, reusing its storage (no allocation per frame in a loop).
  void render(int index, Frame& frame);

 private:
  /// Object indices (0-based) whose surfaces moved between frame index-1 and index.
  std::vector<std::uint8_t> moved_objects(int index) const;
  const std::vector<std::uint16_t>& instance_ids_of(int index);

  SceneSpec spec_;
  RenderOptions options_;
  std::vector<std::string> warnings_;
  World world_;
  std::unique_ptr<Caster> caster_;
  NoiseModel noise_;
  int cached_index_ = -1;  ///< frame whose instance ids are cached
  std::vector<std::uint16_t> cached_ids_;
};

}  // namespace kinsim
