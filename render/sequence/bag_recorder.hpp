#pragma once
/// Frames into a ROS 1 bag. The recorder lives in the shared module kinsim_rosbag.so
/// (render/sequence/rosbag/), loaded only when a sequence is written in the rosbag layout: ROS's
/// libraries (and the Python runtime that librospack pulls in) never load with any other
/// command, nor with a program that links kinsim::render.

#include <filesystem>
#include <memory>

#include "render/frame/frame.hpp"

namespace kinsim {

class BagRecorder {
 public:
  virtual ~BagRecorder() = default;
  /// Appends the frame's messages (openni_frames.hpp's topics), stamped frame.time.
  virtual void write(const Frame& frame) = 0;
  /// Writes the bag's index and closes the file; nothing may be written after.
  virtual void close() = 0;
};

/// The module's entry point: a recorder writing a new bag at `file`; throws on failure.
using OpenBagRecorder = BagRecorder* (*)(const char* file);
inline constexpr const char* kBagRecorderEntry = "kinsim_rosbag_recorder_open";
inline constexpr const char* kBagModuleFile = "kinsim_rosbag.so";

/// Loads kinsim_rosbag.so from $KINSIM_MODULE_DIR, beside the running executable, the install
/// folder or the build folder, in that order; throws std::runtime_error saying why it cannot.
OpenBagRecorder load_bag_module();

}  // namespace kinsim
