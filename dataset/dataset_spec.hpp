#pragma once
/// A labeled dataset as its YAML spec describes it: which models (seeded generators or mesh
/// files), seen from which views, by which sensors, with or without noise. Validated once, with
/// the file and line of every problem, before anything is rendered or written.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/sensor/noise_config.hpp"
#include "render/sensor/sensor_model.hpp"

namespace kinsim {

/// Caran et al.'s protocol: 16 azimuths (degrees) x 3 distances (metres).
const std::vector<double>& caran_azimuths_deg();
const std::vector<double>& caran_distances();

/// One `models:` entry: `count` instances of a generator, seeds first_seed.., or one mesh file.
struct ModelEntry {
  std::string generator;  ///< empty for a mesh file
  std::uint64_t first_seed = 0;
  int count = 1;
  std::optional<std::filesystem::path> mesh;  ///< resolved against the spec's folder
  std::string name;                           ///< a mesh instance's name (default: file stem)
  std::string class_name;                     ///< default: the generator's name
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  std::string split;           ///< free label recorded with every sample ("train", "test", ...)
  std::string noise = "none";  ///< "none", "kinect" or "kinect-fast"
  bool room = false;           ///< seen inside the spec's `room:` (walls, other furniture)
  int line = 0;
};

/// The `room:` section: a furnished room that models with `room: true` stand in (Caran's
/// test scenes: walls, a floor and other furniture partly hiding the object). The furniture is
/// drawn per instance from its own seeds, so it never repeats a model of the dataset.
struct RoomSpec {
  double half_extent = 4.0;  ///< m: the walls stand on the square of this half-width around
                             ///< the object; every view must lie inside it
  double wall_height = 2.6;  ///< m, a usual ceiling height
  int furniture = 4;         ///< other pieces placed around the object (fewer if they do not fit)
  std::vector<std::string> generators = {"chair", "table", "bookshelf"};
  std::uint64_t first_seed = 1'000'000;  ///< furniture seeds: first_seed + instance x furniture + k
  int line = 0;
};

/// Where the camera stands: on a circle around the object's vertical axis, at sensor height,
/// looking at the middle of the object's bounding box.
struct ViewSpec {
  std::vector<double> azimuths_deg = caran_azimuths_deg();  ///< 0 = in front (+x), CCW from above
  std::vector<double> distances = caran_distances();        ///< m along the floor to the axis
  double sensor_height = 1.0;  ///< m above the floor: a sensor on a mobile robot's mast

  std::size_t count() const { return azimuths_deg.size() * distances.size(); }
};

struct DatasetSpec {
  std::string file;  ///< as named by the user, for messages
  std::filesystem::path base_dir;
  std::string text;  ///< the spec file's bytes, hashed into dataset.json
  std::string description;
  std::uint64_t seed = 0;
  std::vector<SensorModel> sensors = {SensorModel::kinect_qvga()};
  ViewSpec views;
  bool floor = true;
  std::optional<RoomSpec> room;
  std::vector<ModelEntry> models;
};

/// Parses and validates a dataset spec; throws SceneError "<file>:<line>: <cause>".
DatasetSpec load_dataset_spec(const std::filesystem::path& file);
DatasetSpec parse_dataset_spec(const std::string& yaml, const std::string& display_name,
                               const std::filesystem::path& base_dir);

}  // namespace kinsim
