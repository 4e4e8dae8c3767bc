#pragma once
/// Every sample of a dataset, in one fixed order, each with an identity that does not depend on
/// how the work is split: its key names its files and seeds its noise, so any shard renders
/// exactly the bytes a single process would.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dataset/dataset_spec.hpp"
#include "render/mesh/model.hpp"

namespace kinsim {

/// One object of the dataset: a generator instance or a mesh file.
struct DatasetInstance {
  std::string key;  ///< "chair-17" (generator-seed) or the mesh entry's name
  std::string class_name;
  std::uint16_t class_id = 0;     ///< 1-based, classes in order of first appearance
  std::uint32_t instance_id = 0;  ///< 1-based, in spec order
  std::string split;
  std::string noise;   ///< "none" or "kinect"
  std::string source;  ///< "chair --seed 17" or the mesh path as the spec gives it
  std::string generator;
  std::uint64_t seed = 0;
  std::shared_ptr<const Model> mesh;  ///< loaded mesh files; generators are built on demand
  bool room = false;                  ///< stands in the spec's room
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

/// One labeled view: instance x sensor x distance x azimuth, in that nesting order.
struct DatasetSample {
  std::size_t index = 0;
  std::size_t instance = 0;  ///< into DatasetPlan::instances
  std::size_t sensor = 0;    ///< into DatasetSpec::sensors
  double azimuth_deg = 0.0;
  double distance = 0.0;
  std::string key;  ///< "chair-17/kinect-qvga/d2000_az030": the sample's files' stem
};

struct DatasetPlan {
  std::vector<std::string> classes;
  std::vector<DatasetInstance> instances;
  std::vector<DatasetSample> samples;
};

/// Enumerates the spec and loads its mesh files (throws SceneError "<spec>:<line>: ..." for a
/// mesh that cannot be used), so every input problem shows before anything is written.
DatasetPlan plan_dataset(const DatasetSpec& spec, std::vector<std::string>* warnings = nullptr);

/// Samples [begin, end) of shard `shard` of `num_shards`: contiguous, sizes differing by at most
/// one, so a shard touches few instances and every sample belongs to exactly one shard.
struct SampleRange {
  std::size_t begin = 0, end = 0;
};
SampleRange shard_range(std::size_t samples, int shard, int num_shards);

/// The noise seed of a sample: the spec's seed mixed with the sample's key.
std::uint64_t sample_seed(std::uint64_t spec_seed, const std::string& key);

/// The instance's model: the loaded mesh, or the generator's instance built now.
std::shared_ptr<const Model> instance_model(const DatasetInstance& instance);

}  // namespace kinsim
