#include "harness/dataset_views.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <mutex>
#include <stdexcept>

#include <Eigen/Geometry>

#include "common/parallel.hpp"
#include "core/io/pcd_cloud.hpp"
#include "dataset/dataset_manifest.hpp"

namespace kinsim::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

recognition::ViewRecord view_record(const json& m) {
  recognition::ViewRecord r;
  r.class_name = m.at("class").get<std::string>();
  r.instance = m.at("instance").get<std::string>();
  r.sample = m.at("key").get<std::string>();
  r.sensor = m.at("sensor").get<std::string>();
  r.azimuth_deg = m.at("view").at("azimuth_deg").get<double>();
  r.distance = m.at("view").at("distance").get<double>();
  const json& pose = m.at("object_in_camera");
  const auto p = pose.at("position").get<std::array<double, 3>>();
  const auto q = pose.at("orientation_wxyz").get<std::array<double, 4>>();
  r.object_in_camera = {p[0], p[1], p[2], q[0], q[1], q[2], q[3]};
  return r;
}

/// The sample's object cloud: the file the manifest lists as "<key>.object.pcd".
fs::path object_cloud(const fs::path& dir, const json& m) {
  for (const json& f : m.at("files")) {
    const std::string path = f.at("path").get<std::string>();
    if (path.size() > 11 && path.compare(path.size() - 11, 11, ".object.pcd") == 0)
      return dir / path;
  }
  throw std::runtime_error("sample " + m.at("key").get<std::string>() + " lists no object cloud");
}

/// The manifest's "camera_pose" (position, orientation_wxyz) as an isometry.
Eigen::Isometry3d camera_pose(const json& m) {
  const json& pose = m.at("camera_pose");
  const auto p = pose.at("position").get<std::array<double, 3>>();
  const auto q = pose.at("orientation_wxyz").get<std::array<double, 4>>();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return t;
}

void describe(const fs::path& dir, const recognition::ObjectVfhOptions& options, DatasetView& v) {
  const core::PcdCloud cloud = core::read_pcd(object_cloud(dir, v.manifest).string());
  v.record.points = cloud.points.size();
  v.range = recognition::median_range(cloud.points, options.viewpoint);
  try {
    if (v.manifest.contains("camera_pose")) {
      const Eigen::Isometry3d camera = camera_pose(v.manifest);
      v.extent = recognition::view_extent(cloud.points, camera);
      v.profile = recognition::height_profile(cloud.points, camera);
    }
  } catch (const std::invalid_argument&) {
    // no finite point: the VFH below says why the view is skipped
  }
  try {
    v.signature = recognition::object_vfh(cloud.points, options);
  } catch (const std::invalid_argument& e) {
    v.skipped = e.what();
  }
}

}  // namespace

std::vector<DatasetView> read_dataset_views(
    const fs::path& dir, const std::vector<std::string>& splits,
    const recognition::ObjectVfhOptions& descriptor, int threads,
    const std::function<void(std::size_t, std::size_t)>& progress) {
  const fs::path manifest = dir / dataset_layout::kManifest;
  if (!fs::exists(manifest))
    throw std::runtime_error(manifest.string() +
                             ": missing (not a finished dataset folder; run kinsim dataset)");
  std::vector<DatasetView> views;
  std::size_t line = 0;
  for (const ManifestRecord& r : read_manifest(manifest)) {
    ++line;
    DatasetView v;
    try {
      v.manifest = json::parse(r.line);
      v.split = v.manifest.at("split").get<std::string>();
      v.noise = v.manifest.at("noise").get<std::string>();
      if (!splits.empty() && std::find(splits.begin(), splits.end(), v.split) == splits.end())
        continue;
      v.record = view_record(v.manifest);
    } catch (const json::exception& e) {
      throw std::runtime_error(manifest.string() + ":" + std::to_string(line) + ": " + e.what());
    }
    views.push_back(std::move(v));
  }
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  recognition::ObjectVfhOptions one_thread = descriptor;
  one_thread.threads = 1;  // the views themselves run in parallel
  parallel_for(views.size(), threads, [&](std::size_t i) {
    DatasetView& v = views[i];
    if (v.manifest.value("object_points", std::size_t{1}) == 0) {
      v.skipped = "the object left no point in the view";  // its PCD has no point to read
    } else {
      describe(dir, one_thread, v);
    }
    const std::size_t d = ++done;
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress(d, views.size());
    }
  });
  return views;
}

recognition::VfhViewDatabase view_database(const std::vector<DatasetView>& views) {
  recognition::VfhViewDatabase db;
  for (const DatasetView& v : views)
    if (v.signature) {
      recognition::ViewRecord r = v.record;
      r.extent = v.extent;
      r.profile = v.profile;
      db.add(std::move(r), *v.signature);
    }
  return db;
}

}  // namespace kinsim::harness
