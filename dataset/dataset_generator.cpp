#include "dataset/dataset_generator.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/parallel.hpp"
#include "dataset/bop_layout.hpp"
#include "dataset/bop_model.hpp"
#include "dataset/bop_sample.hpp"
#include "dataset/bop_scene_files.hpp"
#include "dataset/dataset_manifest.hpp"
#include "dataset/model_stage.hpp"
#include "render/io/pcd_io.hpp"
#include "render/io/sha256.hpp"
#include "render/noise/noise_config_json.hpp"
#include "render/sequence/manifest_json.hpp"

#ifndef KINSIM_VERSION
#define KINSIM_VERSION "0.0.0"
#endif

namespace kinsim {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// Appends finished samples' manifest lines, one write(2) per line, so a killed run leaves at
/// most its last line cut (read_manifest skips it).
class Journal {
 public:
  explicit Journal(const fs::path& file) : file_(file) {
    fs::create_directories(file.parent_path());
    fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(file.string() + ": cannot open: " + std::strerror(errno));
    // A line cut by a kill stays cut, but the next one starts on a line of its own.
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    if (!ec && size > 0) {
      std::ifstream in(file, std::ios::binary);
      in.seekg(static_cast<std::streamoff>(size) - 1);
      if (in.get() != '\n') append("");
    }
  }
  ~Journal() {
    if (fd_ >= 0) ::close(fd_);
  }
  void append(const std::string& line) {
    const std::string text = line + "\n";  // an empty line ends a cut one
    std::lock_guard<std::mutex> lock(mutex_);
    if (::write(fd_, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
      throw std::runtime_error(file_.string() + ": cannot write: " + std::strerror(errno));
  }
  void remove() {
    ::close(fd_);
    fd_ = -1;
    fs::remove(file_);
    std::error_code ec;
    fs::remove(file_.parent_path(), ec);  // only if no other shard's journal is left
  }

 private:
  fs::path file_;
  int fd_ = -1;
  std::mutex mutex_;
};

/// What one worker keeps between samples: the stage of its current instance, a frame, the
/// noise models.
struct Worker {
  std::unique_ptr<ModelStage> stage;
  std::unique_ptr<bop::ObjectSilhouette> silhouette;  ///< the BOP layout's; of stage's object
  Frame frame;
  Frame unoccluded;
  PointSet object;
  std::string frame_bytes;
  NoiseModel none{*NoiseConfig::preset("none")};
  NoiseModel kinect{*NoiseConfig::preset("kinect")};
  NoiseModel kinect_fast{*NoiseConfig::preset("kinect-fast")};
  NoiseModel kinect_white{*NoiseConfig::preset("kinect-white")};
};

struct SampleFiles {
  std::string frame_path, object_path;
};

SampleFiles sample_files(const DatasetSample& s) {
  return {"samples/" + s.key + ".pcd", "samples/" + s.key + ".object.pcd"};
}

/// Writes `bytes` to dir/relative and returns its manifest entry.
json write_hashed(const fs::path& dir, const std::string& relative, const std::string& bytes) {
  write_file_atomic(dir / relative, bytes);
  return {{"path", relative}, {"sha256", sha256_hex(bytes)}, {"bytes", bytes.size()}};
}

/// What the room did to the view: the furniture and where it stands, the pixels of the object
/// each piece (or the walls) hides, and the share of the object left in view.
json room_record(const ModelStage& stage, const SensorModel& sensor,
                 const Eigen::Isometry3d& camera, const Frame& f, Frame& unoccluded) {
  stage.render_unoccluded(sensor, camera, unoccluded);
  std::map<std::uint16_t, std::size_t> hidden;
  std::size_t alone = 0, seen = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (unoccluded.instance_id[i] != ModelStage::kObjectLabel) continue;
    ++alone;
    if (f.instance_id[i] == ModelStage::kObjectLabel)
      ++seen;
    else
      ++hidden[f.instance_id[i]];
  }
  json furniture = json::array(), occluders = json::array();
  for (std::size_t k = 0; k < stage.furniture().size(); ++k) {
    const RoomPiece& p = stage.furniture()[k];
    const auto label = static_cast<std::uint16_t>(stage.walls_label() + 1 + k);
    furniture.push_back({{"key", p.key},
                         {"class", p.class_name},
                         {"label", label},
                         {"source", p.generator + " --seed " + std::to_string(p.seed)},
                         {"pose", pose_json(p.pose)}});
    if (hidden.count(label))
      occluders.push_back({{"key", p.key}, {"label", label}, {"pixels", hidden[label]}});
  }
  if (hidden.count(stage.walls_label()))
    occluders.push_back({{"key", "walls"},
                         {"label", stage.walls_label()},
                         {"pixels", hidden[stage.walls_label()]}});
  return {
      {"walls_label", stage.walls_label()},
      {"furniture", furniture},
      {"unoccluded_pixels", alone},
      {"visible_fraction", alone ? static_cast<double>(seen) / static_cast<double>(alone) : 0.0},
      {"occluders", occluders}};
}

/// The sample's files in the kinsim layout: the frame and the object's cloud as PCD.
json kinsim_files(const fs::path& dir, const DatasetSample& s, Worker& w) {
  const SampleFiles files = sample_files(s);
  frame_pcd_bytes(w.frame, Eigen::Isometry3d::Identity(), w.frame_bytes);
  return {write_hashed(dir, files.frame_path, w.frame_bytes),
          write_hashed(dir, files.object_path, points_pcd_bytes(w.object))};
}

/// The sample's files in the BOP layout (with the object's model at its first image); its
/// entries of the scene files go into the record's "bop".
json bop_files(const fs::path& dir, const bop::ImageId& id, const Eigen::Isometry3d& object_pose,
               Worker& w, json& record) {
  if (!w.silhouette) w.silhouette = std::make_unique<bop::ObjectSilhouette>(w.stage->object());
  bop::SampleFiles b =
      bop::sample_files(id, w.frame, ModelStage::kObjectLabel, *w.silhouette, object_pose);
  if (id.im_id == 0) {
    const bop::BopModel model = bop::bop_model(w.stage->object());
    b.files.emplace_back(bop::model_path(id.obj_id),
                         bop::model_ply_bytes(model, "kinsim " + w.stage->object().name + ", mm"));
    b.annotation["model_info"] = bop::model_info(model);
  }
  json files = json::array();
  for (const auto& [path, bytes] : b.files) files.push_back(write_hashed(dir, path, bytes));
  record["bop"] = std::move(b.annotation);
  return files;
}

std::string render_sample(const DatasetSpec& spec, const DatasetPlan& plan, const DatasetSample& s,
                          const DatasetRunOptions& o, Worker& w) {
  const fs::path& dir = o.out;
  const DatasetInstance& inst = plan.instances[s.instance];
  if (!w.stage || w.stage->instance() != s.instance) {
    w.stage = std::make_unique<ModelStage>(inst, spec.floor, inst.room ? &*spec.room : nullptr,
                                           spec.views, spec.seed);
    w.silhouette.reset();
  }
  const SensorModel& sensor = spec.sensors[s.sensor];
  const Eigen::Isometry3d camera =
      w.stage->camera(s.azimuth_deg, s.distance, spec.views.sensor_height);
  const std::uint64_t seed = sample_seed(spec.seed, s.key);
  const NoiseModel* noise = inst.noise == "kinect"         ? &w.kinect
                            : inst.noise == "kinect-fast"  ? &w.kinect_fast
                            : inst.noise == "kinect-white" ? &w.kinect_white
                                                           : &w.none;
  w.stage->render(sensor, camera, noise, seed, w.frame);
  const Frame& f = w.frame;

  // The object's cloud: its labelled pixels that returned depth.
  PointSet& object = w.object;
  object.points.clear();
  object.colors.clear();
  std::size_t pixels = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.instance_id[i] != ModelStage::kObjectLabel) continue;
    ++pixels;
    if (!std::isfinite(f.depth[i])) continue;
    object.points.push_back(f.points[i]);
    object.colors.push_back(f.rgb[i]);
  }
  json record;
  record["index"] = s.index;
  record["key"] = s.key;
  record["instance"] = inst.key;
  record["instance_id"] = inst.instance_id;
  record["class"] = inst.class_name;
  record["class_id"] = inst.class_id;
  record["split"] = inst.split;
  record["source"] = inst.source;
  record["sensor"] = sensor.name;
  record["noise"] = inst.noise;
  record["noise_seed"] = seed;
  record["view"] = {{"azimuth_deg", s.azimuth_deg},
                    {"distance", s.distance},
                    {"sensor_height", spec.views.sensor_height}};
  record["camera_pose"] = pose_json(camera);
  const Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();
  record["object_pose"] = pose_json(object_pose);
  record["object_in_camera"] = pose_json(camera.inverse() * object_pose);
  record["object_pixels"] = pixels;
  record["object_points"] = object.size();
  if (w.stage->in_room()) record["room"] = room_record(*w.stage, sensor, camera, f, w.unoccluded);
  json files = o.layout == dataset_layout::kBopLayout
                   ? bop_files(dir, bop::image_id(spec, plan, s), object_pose, w, record)
                   : kinsim_files(dir, s, w);
  record["files"] = std::move(files);
  return record.dump();
}

/// Every record already in the folder, by key: the final manifest, shard parts, journals.
std::map<std::string, ManifestRecord> previous_records(const fs::path& dir) {
  std::map<std::string, ManifestRecord> out;
  std::vector<fs::path> files;
  if (fs::exists(dir / dataset_layout::kManifest)) files.push_back(dir / dataset_layout::kManifest);
  for (const char* sub : {dataset_layout::kParts, dataset_layout::kJournal}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir / sub, ec))
      if (e.path().extension() == ".jsonl") files.push_back(e.path());
  }
  for (const fs::path& f : files)
    for (ManifestRecord& r : read_manifest(f)) out.emplace(r.key, std::move(r));
  return out;
}

void prepare_folder(const fs::path& dir, const std::string& description) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw std::runtime_error(dir.string() + ": cannot create the output folder: " +
                             (ec ? ec.message() : "not a folder"));
  const fs::path file = dir / dataset_layout::kDescription;
  if (fs::exists(file)) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str() != description)
      throw std::runtime_error(dir.string() +
                               ": holds another dataset (its dataset.json differs: another spec, "
                               "seed or kinsim version); choose another --out");
    return;
  }
  write_file_atomic(file, description);
}

/// True when some sample file of this dataset is in place: any file but dataset.json and the
/// journal.
bool any_sample_written(const fs::path& dir) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string top = fs::relative(it->path(), dir, ec).begin()->string();
    if (top == dataset_layout::kDescription || top == dataset_layout::kJournal) continue;
    if (it->is_regular_file(ec)) return true;
  }
  return false;
}

/// dataset.json's account of the BOP layout: the mapping of dataset/bop_layout.hpp.
void describe_bop_layout(json& d) {
  d["layout"] = dataset_layout::kBopLayout;
  d["files"] = {
      {"models/obj_<obj_id>.ply",
       "the object in its model frame (the world frame of its samples), mm, binary PLY with "
       "vertex normals and colours; models/models_info.json: diameter, min_*, size_* (mm)"},
      {"<split>/<scene_id>/rgb/<im_id>.png", "8-bit RGB"},
      {"<split>/<scene_id>/depth/<im_id>.png",
       "16-bit, depth along the optical axis in mm = value x depth_scale, 0 = no return"},
      {"<split>/<scene_id>/mask/<im_id>_<gt_id>.png", "the object rendered alone, 0 or 255"},
      {"<split>/<scene_id>/mask_visib/<im_id>_<gt_id>.png",
       "the object's pixels in the frame, 0 or 255"},
      {"<split>/<scene_id>/scene_camera.json, scene_gt.json, scene_gt_info.json",
       "per im_id, as bop_toolkit writes them"}};
  d["bop"] = {{"depth_scale", bop::kDepthScale},
              {"obj_id", "the instance's id"},
              {"scene_id", "the instance's id: one object, every view by every sensor"},
              {"im_id",
               "the sample's place among its instance's samples (sensor, distance, "
               "azimuth), from 0"},
              {"gt_id", "0, the one annotated object of an image"},
              {"split",
               std::string("the model entry's split; ") + bop::kDefaultSplit + " when it has none"},
              {"units", "mm (models, cam_t_m2c, cam_t_w2c, depth x depth_scale)"}};
}

}  // namespace

std::string dataset_description(const DatasetSpec& spec, const DatasetPlan& plan,
                                const std::string& layout) {
  json d;
  d["format"] = "kinsim-dataset-1";
  d["kinsim_version"] = KINSIM_VERSION;
  d["description"] = spec.description;
  d["spec_sha256"] = sha256_hex(spec.text);
  d["seed"] = spec.seed;
  d["num_samples"] = plan.samples.size();
  json sensors = json::array();
  for (const auto& s : spec.sensors) sensors.push_back(sensor_json(s));
  d["sensors"] = sensors;
  d["views"] = {{"azimuths_deg", spec.views.azimuths_deg},
                {"distances", spec.views.distances},
                {"sensor_height", spec.views.sensor_height},
                {"floor", spec.floor}};
  d["noise"] = {{"none", noise_config_json(*NoiseConfig::preset("none"))},
                {"kinect", noise_config_json(*NoiseConfig::preset("kinect"))},
                {"kinect-fast", noise_config_json(*NoiseConfig::preset("kinect-fast"))},
                {"kinect-white", noise_config_json(*NoiseConfig::preset("kinect-white"))}};
  json classes = json::array();
  for (std::size_t c = 0; c < plan.classes.size(); ++c)
    classes.push_back({{"id", c + 1}, {"name", plan.classes[c]}});
  d["classes"] = classes;
  json instances = json::array();
  for (const auto& i : plan.instances) {
    instances.push_back({{"id", i.instance_id},
                         {"key", i.key},
                         {"class", i.class_name},
                         {"class_id", i.class_id},
                         {"split", i.split},
                         {"noise", i.noise},
                         {"source", i.source}});
    if (i.room) instances.back()["room"] = true;
  }
  d["instances"] = instances;
  d["labels"] = {{"0", "nothing hit"}, {"1", "the object"}, {"2", "the floor"}};
  if (spec.room) {
    // Only specs with a room carry these keys, so every other dataset.json stays as it was.
    const RoomSpec& r = *spec.room;
    d["room"] = {{"half_extent", r.half_extent},
                 {"wall_height", r.wall_height},
                 {"furniture", r.furniture},
                 {"generators", r.generators},
                 {"first_seed", r.first_seed}};
    d["labels"]["3 (room)"] = "the walls (the floor's label + 1 without a floor)";
    d["labels"]["4.. (room)"] = "the room's furniture, as each sample's room.furniture lists it";
  }
  d["files"] = {
      {"<key>.pcd",
       "the organized frame: binary PCD, PCL PointXYZRGBL (x y z rgba label), NaN = no return"},
      {"<key>.object.pcd",
       "the object's points (label 1 with depth): binary PCD, PCL PointXYZRGB, unorganized"}};
  d["conventions"] = {{"world", "right-handed, z up, metres; the object stands at the origin"},
                      {"cloud", "optical frame: x right, y down, z forward"},
                      {"camera_pose", "optical frame in the world"},
                      {"object_in_camera", "object frame in the optical frame"},
                      {"azimuth", "degrees, 0 = camera on +x, counter-clockwise from above"},
                      {"distance", "metres along the floor from the camera to the object's axis"}};
  if (layout == dataset_layout::kBopLayout) describe_bop_layout(d);
  return d.dump(1) + "\n";
}

namespace {

DatasetRunResult render_samples(const DatasetSpec& spec, const DatasetPlan& plan,
                                const DatasetRunOptions& o,
                                const std::function<void(std::size_t, std::size_t)>& progress) {
  const fs::path& dir = o.out;
  const std::map<std::string, ManifestRecord> previous = previous_records(dir);

  const SampleRange range = shard_range(plan.samples.size(), o.shard, o.num_shards);
  const std::size_t n = range.end - range.begin;
  DatasetRunResult result;
  result.samples = n;
  Journal journal(dir / dataset_layout::kJournal /
                  dataset_layout::shard_file(o.shard, o.num_shards));

  // Chunks of consecutive samples of one instance, so a worker reuses its stage.
  constexpr std::size_t kChunk = 8;
  std::vector<SampleRange> chunks;
  for (std::size_t b = range.begin; b < range.end;) {
    std::size_t e = b + 1;
    while (e < range.end && e - b < kChunk && plan.samples[e].instance == plan.samples[b].instance)
      ++e;
    chunks.push_back({b, e});
    b = e;
  }

  std::vector<std::string> lines(n);
  std::atomic<std::size_t> next{0}, done{0}, kept{0};
  std::atomic<bool> failed{false};
  std::mutex progress_mutex;
  const int workers =
      std::min<int>(resolve_threads(o.threads), std::max<std::size_t>(1, chunks.size()));
  parallel_for(static_cast<std::size_t>(workers), workers, [&](std::size_t) {
    Worker w;
    try {
      for (std::size_t c; !failed && (c = next.fetch_add(1)) < chunks.size();) {
        for (std::size_t i = chunks[c].begin; i < chunks[c].end; ++i) {
          const DatasetSample& s = plan.samples[i];
          auto it = previous.find(s.key);
          if (it != previous.end() && it->second.index == s.index &&
              check_record_files(dir, it->second)) {
            lines[i - range.begin] = it->second.line;
            ++kept;
          } else {
            lines[i - range.begin] = render_sample(spec, plan, s, o, w);
            journal.append(lines[i - range.begin]);
          }
          const std::size_t d = ++done;
          if (progress) {
            std::lock_guard<std::mutex> lock(progress_mutex);
            progress(d, n);
          }
        }
      }
    } catch (...) {
      failed = true;
      throw;
    }
  });

  std::string manifest;
  for (const std::string& l : lines) manifest += l + "\n";
  if (o.sharded) {
    write_file_atomic(
        dir / dataset_layout::kParts / dataset_layout::shard_file(o.shard, o.num_shards), manifest);
  } else {
    write_file_atomic(dir / dataset_layout::kManifest, manifest);
    fs::remove_all(dir / dataset_layout::kParts);  // this manifest supersedes any parts
    if (o.layout == dataset_layout::kBopLayout) bop::write_scene_files(dir);
  }
  journal.remove();
  result.kept = kept;
  result.rendered = n - result.kept;
  return result;
}

}  // namespace

DatasetRunResult generate_dataset(const DatasetSpec& spec, const DatasetPlan& plan,
                                  const DatasetRunOptions& o,
                                  const std::function<void(std::size_t, std::size_t)>& progress) {
  const fs::path& dir = o.out;
  std::error_code ec;
  const bool fresh = !fs::exists(dir, ec) || fs::is_empty(dir, ec);
  if (o.layout == dataset_layout::kBopLayout)
    bop::check_spec(spec);
  else if (o.layout != dataset_layout::kKinsimLayout)
    throw std::runtime_error("unknown dataset layout '" + o.layout + "' (expected kinsim or bop)");
  prepare_folder(dir, dataset_description(spec, plan, o.layout));
  remove_stale_temporaries(dir);  // a killed run's; a resumed folder must equal a fresh one
  try {
    return render_samples(spec, plan, o, progress);
  } catch (...) {
    // A run that fails before finishing its first sample leaves nothing behind.
    if (fresh && !any_sample_written(dir)) fs::remove_all(dir, ec);
    throw;
  }
}

}  // namespace kinsim
