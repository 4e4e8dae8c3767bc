#pragma once
/// The rosbag layout's one file, DIR/sequence.bag: a ROS 1 bag with the topics openni_launch
/// publishes (render/sequence/openni_frames.hpp), written to a temporary in DIR and renamed into
/// place when the sequence ends, so a folder never holds a half-written bag.

#include <filesystem>
#include <memory>
#include <string>

#include "common/atomic_file.hpp"
#include "render/frame/frame.hpp"
#include "render/scene/world.hpp"
#include "render/sequence/bag_recorder.hpp"

namespace kinsim {

class RosbagLayout {
 public:
  static constexpr const char* kFile = "sequence.bag";

  /// Checks that every object's name can be its tf frame and loads the bag module; throws
  /// std::runtime_error before anything is created (DIR included) when either fails.
  RosbagLayout(const std::filesystem::path& dir, const World& world);
  ~RosbagLayout();
  RosbagLayout(const RosbagLayout&) = delete;
  RosbagLayout& operator=(const RosbagLayout&) = delete;

  /// Appends one frame's messages; frames are recorded in the order they are written.
  void write(const Frame& frame);
  /// Closes the bag and renames it into place; returns its path relative to DIR.
  std::string finish();

 private:
  /// Runs `step`, its errors rethrown as one line naming DIR/sequence.bag.
  template <class Step>
  auto naming_the_bag(Step step) const;

  // In this order: the checks before the temporary exists, the bag closed before it goes.
  OpenBagRecorder open_;
  AtomicWrite file_;
  std::unique_ptr<BagRecorder> recorder_;
};

/// Empty when `name` can be a tf frame id beside the camera's, else why not.
std::string tf_frame_problem(const std::string& name);

}  // namespace kinsim
