#pragma once
/// Frames to files in the layouts dataset tools read: kinsim's own (PCD, 16-bit PNG, EXR,
/// labels, motion, previews), the TUM RGB-D benchmark's, or one ROS 1 bag as openni_launch
/// records a Kinect. Every file is written atomically and listed with its SHA-256 in
/// manifest.json.

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "render/frame/frame.hpp"
#include "render/scene/scene_spec.hpp"
#include "render/scene/world.hpp"

namespace kinsim {

enum class OutputLayout { kKinsim, kTum, kRosbag };

/// "kinsim", "tum" or "rosbag", as --layout and manifest.json spell it.
const char* layout_name(OutputLayout layout);

class RosbagLayout;

/// What VIEWPOINT in a PCD holds.
enum class ViewpointConvention {
  kSensor,  ///< the sensor pose in the cloud's own (optical) frame: identity, as OpenNI writes
  kWorld,   ///< the camera's pose in the world, so viewers show a sequence registered
};

struct OutputOptions {
  OutputLayout layout = OutputLayout::kKinsim;
  ViewpointConvention viewpoint = ViewpointConvention::kSensor;
  bool previews = true;
  int threads = 0;
};

class SequenceWriter {
 public:
  /// Throws before any file is written when the layout cannot be written (rosbag: an object
  /// name that cannot be a tf frame, or the bag module missing).
  SequenceWriter(std::filesystem::path dir, const SceneSpec& spec, const World& world,
                 OutputOptions options, std::string command_line);
  ~SequenceWriter();

  /// Writes one frame's files (in parallel, one task per file).
  void write(const Frame& frame);
  /// Writes the index files (manifest.json; TUM's rgb.txt, depth.txt, groundtruth.txt) and
  /// renames the bag into place.
  void finish();

  const std::filesystem::path& dir() const { return dir_; }
  /// Relative path -> SHA-256 of every file written so far.
  const std::map<std::string, std::string>& files() const { return files_; }

 private:
  void record(const std::string& relative);
  void write_index(const std::string& relative, const std::string& text);
  void write_kinsim(const Frame& frame);
  void write_tum(const Frame& frame);
  void finish_tum();

  std::filesystem::path dir_;
  const SceneSpec& spec_;
  const World& world_;
  OutputOptions options_;
  std::string command_line_;
  std::unique_ptr<RosbagLayout> bag_;
  std::mutex mutex_;
  std::map<std::string, std::string> files_;
  struct FrameRecord {
    int index;
    double time;
    Eigen::Isometry3d camera;
    std::vector<ObjectPose> objects;
  };
  std::vector<FrameRecord> frames_;
};

/// Six-digit frame number, as files are named: 000042.
std::string frame_name(int index);

}  // namespace kinsim
