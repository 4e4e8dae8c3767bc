#include "render/sequence/rosbag_layout.hpp"

#include <algorithm>
#include <stdexcept>

#include "render/sequence/bag_recorder.hpp"
#include "render/sequence/openni_frames.hpp"

namespace kinsim {

namespace {

/// The module's entry point, once every object's name is known to make a good tf frame; throws
/// for the first that does not, or when the module cannot be loaded (saying what is missing).
OpenBagRecorder checked_module(const World& world) {
  for (const WorldObject& o : world.objects()) {
    const std::string problem = tf_frame_problem(o.name);
    if (!problem.empty())
      throw std::runtime_error("--layout rosbag: object '" + o.name + "': " + problem);
  }
  return load_bag_module();
}

}  // namespace

template <class Step>
auto RosbagLayout::naming_the_bag(Step step) const {
  try {
    return step();
  } catch (const std::exception& e) {
    // rosbag's messages name the temporary; the user knows the bag by its final name.
    throw std::runtime_error(file_.target().string() + ": " + e.what());
  }
}

std::string tf_frame_problem(const std::string& name) {
  if (name.empty()) return "a tf frame needs a name";
  const auto& camera = openni::kCameraFrames;
  if (name == openni::kWorldFrame || std::find(camera.begin(), camera.end(), name) != camera.end())
    return "its name is a tf frame the bag gives the world or the camera; rename the object";
  // tf2 strips a leading slash and the ROS name rules allow no white space.
  if (name.front() == '/') return "a tf frame id may not start with '/'";
  if (std::any_of(name.begin(), name.end(), [](unsigned char c) { return c <= ' ' || c == 127; }))
    return "a tf frame id may not hold white space or control characters";
  return "";
}

RosbagLayout::RosbagLayout(const std::filesystem::path& dir, const World& world)
    : open_(checked_module(world)), file_(dir / kFile) {
  recorder_.reset(naming_the_bag([&] { return open_(file_.temp_path().c_str()); }));
}

RosbagLayout::~RosbagLayout() = default;

void RosbagLayout::write(const Frame& frame) {
  naming_the_bag([&] { recorder_->write(frame); });
}

std::string RosbagLayout::finish() {
  naming_the_bag([&] { recorder_->close(); });
  file_.commit();
  return kFile;
}

}  // namespace kinsim
