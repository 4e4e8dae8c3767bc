#include "render/sequence/sequence_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/parallel.hpp"
#include "render/io/exr_io.hpp"
#include "render/io/pcd_io.hpp"
#include "render/io/png_io.hpp"
#include "render/io/preview.hpp"
#include "render/io/sha256.hpp"
#include "render/noise/noise_config_json.hpp"
#include "render/sequence/depth_units.hpp"
#include "render/sequence/manifest_json.hpp"
#include "render/sequence/openni_frames.hpp"
#include "render/sequence/rosbag_layout.hpp"

#ifndef KINSIM_VERSION
#define KINSIM_VERSION "0.0.0"
#endif

namespace kinsim {

const char* layout_name(OutputLayout layout) {
  switch (layout) {
    case OutputLayout::kTum:
      return "tum";
    case OutputLayout::kRosbag:
      return "rosbag";
    case OutputLayout::kKinsim:
      break;
  }
  return "kinsim";
}

std::string frame_name(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06d", index);
  return buf;
}

namespace {

using nlohmann::json;

std::vector<std::uint8_t> flat_rgb(const std::vector<Rgb8>& rgb) {
  std::vector<std::uint8_t> out(rgb.size() * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i)
    for (int c = 0; c < 3; ++c) out[3 * i + c] = rgb[i][c];
  return out;
}

std::string timestamp(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}

/// The frames and units of every file; the same for every sequence of a layout.
json conventions(OutputLayout layout) {
  json c = {{"world", "right-handed, z up, metres (REP-103)"},
            {"cloud", "optical frame: x right, y down, z forward"},
            {"camera_pose", "optical frame in the world"}};
  if (layout == OutputLayout::kRosbag) {
    c["depth_image"] = "16UC1, millimetres, 0 = no return";
    c["camera_link"] =
        "x forward, y left, z up (REP-103); optical frames x right, y down, z forward";
  } else {
    c["depth_png"] = layout == OutputLayout::kTum ? "uint16, 1/5000 m, 0 = invalid"
                                                  : "uint16, millimetres, 0 = invalid";
  }
  return c;
}

/// What the bag holds, for readers that do not open it: file, topics, tf frames, stamps.
json rosbag_json() {
  const auto texts = [](const auto& names) {
    return std::vector<std::string>(names.begin(), names.end());
  };
  return {{"file", RosbagLayout::kFile},
          {"topics", texts(openni::kTopics)},
          {"world_frame", std::string(openni::kWorldFrame)},
          {"camera_frames", texts(openni::kCameraFrames)},
          {"stamps",
           "header stamp = frame / fps; frame 0 is recorded at 1 ns, the earliest time "
           "a bag holds"}};
}

}  // namespace

SequenceWriter::SequenceWriter(std::filesystem::path dir, const SceneSpec& spec, const World& world,
                               OutputOptions options, std::string command_line)
    : dir_(std::move(dir)),
      spec_(spec),
      world_(world),
      options_(options),
      command_line_(std::move(command_line)) {
  // First: a scene the layout cannot take leaves no folder behind.
  if (options_.layout == OutputLayout::kRosbag) bag_ = std::make_unique<RosbagLayout>(dir_, world_);
  std::filesystem::create_directories(dir_);
}

SequenceWriter::~SequenceWriter() = default;

void SequenceWriter::record(const std::string& relative) {
  const std::string hash = sha256_file(dir_ / relative);
  std::lock_guard<std::mutex> lock(mutex_);
  files_[relative] = hash;
}

void SequenceWriter::write_index(const std::string& relative, const std::string& text) {
  write_file_atomic(dir_ / relative, text);
  record(relative);
}

void SequenceWriter::write(const Frame& frame) {
  if (options_.layout == OutputLayout::kTum)
    write_tum(frame);
  else if (bag_)
    bag_->write(frame);  // one file, written in frame order: nothing to spread over threads
  else
    write_kinsim(frame);
  frames_.push_back({frame.index, frame.time, frame.world_from_camera, frame.objects});
}

namespace {
/// Runs the file writers of one frame concurrently; they touch disjoint files.
void run_all(const std::vector<std::function<void()>>& jobs, int threads) {
  parallel_for(jobs.size(), threads, [&](std::size_t i) { jobs[i](); });
}
}  // namespace

void SequenceWriter::write_kinsim(const Frame& f) {
  const std::string n = frame_name(f.index);
  const int W = f.width(), H = f.height();
  const Eigen::Isometry3d viewpoint = options_.viewpoint == ViewpointConvention::kWorld
                                          ? f.world_from_camera
                                          : Eigen::Isometry3d::Identity();
  std::vector<std::function<void()>> jobs = {
      [&] {
        write_frame_pcd(dir_ / ("cloud/" + n + ".pcd"), f, viewpoint);
        record("cloud/" + n + ".pcd");
      },
      [&] {
        const auto mm = depth_units(f.depth, 1000.0);
        write_png_gray16(dir_ / ("depth/" + n + ".png"), W, H, mm.data());
        record("depth/" + n + ".png");
      },
      [&] {
        write_exr_depth(dir_ / ("depth_exr/" + n + ".exr"), W, H, f.depth.data());
        record("depth_exr/" + n + ".exr");
      },
      [&] {
        write_exr_depth(dir_ / ("gt_depth/" + n + ".exr"), W, H, f.gt_depth.data());
        record("gt_depth/" + n + ".exr");
      },
      [&] {
        const auto rgb = flat_rgb(f.rgb);
        write_png_rgb8(dir_ / ("rgb/" + n + ".png"), W, H, rgb.data());
        record("rgb/" + n + ".png");
      },
      [&] {
        write_png_gray16(dir_ / ("labels/class/" + n + ".png"), W, H, f.class_id.data());
        record("labels/class/" + n + ".png");
      },
      [&] {
        write_png_gray16(dir_ / ("labels/instance/" + n + ".png"), W, H, f.instance_id.data());
        record("labels/instance/" + n + ".png");
      },
      [&] {
        const std::vector<std::uint16_t> m(f.motion.begin(), f.motion.end());  // flags 0..3
        write_png_gray16(dir_ / ("motion/" + n + ".png"), W, H, m.data());
        record("motion/" + n + ".png");
      },
  };
  if (options_.previews)
    jobs.push_back([&] {
      write_preview_png(dir_ / ("preview/" + n + ".png"), f);
      record("preview/" + n + ".png");
    });
  run_all(jobs, options_.threads);
}

void SequenceWriter::write_tum(const Frame& f) {
  const std::string ts = timestamp(f.time);
  const int W = f.width(), H = f.height();
  std::vector<std::function<void()>> jobs = {
      [&] {
        const auto rgb = flat_rgb(f.rgb);
        write_png_rgb8(dir_ / ("rgb/" + ts + ".png"), W, H, rgb.data());
        record("rgb/" + ts + ".png");
      },
      [&] {
        const auto d = depth_units(f.depth, 5000.0);  // TUM: 5000 units per metre
        write_png_gray16(dir_ / ("depth/" + ts + ".png"), W, H, d.data());
        record("depth/" + ts + ".png");
      },
  };
  run_all(jobs, options_.threads);
}

void SequenceWriter::finish_tum() {
  std::string rgb = "# color images\n# file: '" + spec_.file + "'\n# timestamp filename\n";
  std::string depth = "# depth maps\n# file: '" + spec_.file + "'\n# timestamp filename\n";
  std::string gt =
      "# ground truth trajectory\n# file: '" + spec_.file + "'\n# timestamp tx ty tz qx qy qz qw\n";
  for (const FrameRecord& r : frames_) {
    const std::string ts = timestamp(r.time);
    rgb += ts + " rgb/" + ts + ".png\n";
    depth += ts + " depth/" + ts + ".png\n";
    const Eigen::Quaterniond q(r.camera.rotation());
    const Eigen::Vector3d t = r.camera.translation();
    char line[256];
    std::snprintf(line, sizeof line, "%s %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", ts.c_str(), t.x(),
                  t.y(), t.z(), q.x(), q.y(), q.z(), q.w());
    gt += line;
  }
  write_index("rgb.txt", rgb);
  write_index("depth.txt", depth);
  write_index("groundtruth.txt", gt);
}

void SequenceWriter::finish() {
  std::sort(frames_.begin(), frames_.end(),
            [](const FrameRecord& a, const FrameRecord& b) { return a.index < b.index; });
  if (options_.layout == OutputLayout::kTum) finish_tum();
  if (bag_) record(bag_->finish());

  const SensorModel& s = spec_.sensor;
  json m;
  m["kinsim_version"] = KINSIM_VERSION;
  m["command_line"] = command_line_;
  m["scene"] = spec_.file;
  m["seed"] = spec_.seed;
  m["fps"] = spec_.fps;
  m["noise"] = noise_config_json(spec_.noise);
  m["layout"] = layout_name(options_.layout);
  m["pcd_viewpoint"] = options_.viewpoint == ViewpointConvention::kWorld ? "world" : "sensor";
  m["conventions"] = conventions(options_.layout);
  if (bag_) m["rosbag"] = rosbag_json();
  m["sensor"] = sensor_json(s);
  json classes = json::array();
  for (std::size_t c = 0; c < world_.classes().size(); ++c)
    classes.push_back({{"id", c + 1}, {"name", world_.classes()[c]}});
  m["classes"] = classes;
  json objects = json::array();
  for (const WorldObject& o : world_.objects())
    objects.push_back({{"instance_id", o.instance_id},
                       {"name", o.name},
                       {"class_id", o.class_id},
                       {"class", o.class_name},
                       {"source", o.model->source}});
  m["objects"] = objects;
  json frames = json::array();
  for (const FrameRecord& r : frames_) {
    json fo = json::array();
    for (const ObjectPose& p : r.objects) {
      json j = pose_json(p.world_from_object);
      j["instance_id"] = p.instance_id;
      j["moved"] = p.moved;
      fo.push_back(j);
    }
    frames.push_back(
        {{"index", r.index}, {"time", r.time}, {"camera", pose_json(r.camera)}, {"objects", fo}});
  }
  m["frames"] = frames;
  json files = json::array();
  for (const auto& [path, hash] : files_) files.push_back({{"path", path}, {"sha256", hash}});
  m["files"] = files;
  write_file_atomic(dir_ / "manifest.json", m.dump(1) + "\n");
}

}  // namespace kinsim
