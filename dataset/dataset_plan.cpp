#include "dataset/dataset_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "procedural/procedural_model.hpp"
#include "render/mesh/mesh_import.hpp"
#include "render/scene/scene_spec.hpp"
#include "render/scene/yaml_reader.hpp"

namespace kinsim {

namespace {

std::string view_name(double distance, double azimuth_deg) {
  char buf[64];
  const long mm = std::lround(distance * 1000.0);
  if (azimuth_deg == std::floor(azimuth_deg))
    std::snprintf(buf, sizeof buf, "d%04ld_az%03ld", mm, std::lround(azimuth_deg));
  else
    std::snprintf(buf, sizeof buf, "d%04ld_az%07.3f", mm, azimuth_deg);
  return buf;
}

}  // namespace

DatasetPlan plan_dataset(const DatasetSpec& spec, std::vector<std::string>* warnings) {
  DatasetPlan plan;
  std::map<std::filesystem::path, std::shared_ptr<const Model>> meshes;
  auto class_id = [&](const std::string& name) {
    auto it = std::find(plan.classes.begin(), plan.classes.end(), name);
    if (it == plan.classes.end()) it = plan.classes.insert(plan.classes.end(), name);
    return static_cast<std::uint16_t>(it - plan.classes.begin() + 1);
  };
  for (const ModelEntry& e : spec.models) {
    DatasetInstance base;
    base.class_name = e.class_name;
    base.class_id = class_id(e.class_name);
    base.split = e.split;
    base.noise = e.noise;
    base.scale = e.scale;
    base.room = e.room;
    if (e.mesh) {
      auto& cached = meshes[*e.mesh];
      if (!cached) {
        try {
          cached = std::make_shared<const Model>(import_model(*e.mesh, warnings));
        } catch (const MeshError& err) {
          throw SceneError(spec.file + ":" + std::to_string(e.line) + ": " +
                           one_line_cause(err.what()));
        }
      }
      base.mesh = cached;
      base.key = e.name;
      base.source = e.mesh->lexically_relative(spec.base_dir).generic_string();
      base.instance_id = static_cast<std::uint32_t>(plan.instances.size() + 1);
      plan.instances.push_back(base);
      continue;
    }
    for (int k = 0; k < e.count; ++k) {
      DatasetInstance inst = base;
      inst.generator = e.generator;
      inst.seed = e.first_seed + static_cast<std::uint64_t>(k);
      inst.key = e.generator + "-" + std::to_string(inst.seed);
      inst.source = e.generator + " --seed " + std::to_string(inst.seed);
      inst.instance_id = static_cast<std::uint32_t>(plan.instances.size() + 1);
      plan.instances.push_back(inst);
    }
  }
  for (std::size_t i = 0; i < plan.instances.size(); ++i)
    for (std::size_t s = 0; s < spec.sensors.size(); ++s)
      for (double d : spec.views.distances)
        for (double a : spec.views.azimuths_deg) {
          DatasetSample sample;
          sample.index = plan.samples.size();
          sample.instance = i;
          sample.sensor = s;
          sample.azimuth_deg = a;
          sample.distance = d;
          sample.key = plan.instances[i].key + "/" + spec.sensors[s].name + "/" + view_name(d, a);
          plan.samples.push_back(std::move(sample));
        }
  return plan;
}

SampleRange shard_range(std::size_t samples, int shard, int num_shards) {
  const std::size_t n = static_cast<std::size_t>(num_shards);
  const std::size_t i = static_cast<std::size_t>(shard);
  return {samples * i / n, samples * (i + 1) / n};
}

std::uint64_t sample_seed(std::uint64_t spec_seed, const std::string& key) {
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a of the key
  for (char c : key) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  std::uint64_t z = h ^ (spec_seed * 0x9e3779b97f4a7c15ull);  // SplitMix64 finalizer
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::shared_ptr<const Model> instance_model(const DatasetInstance& instance) {
  if (instance.mesh) return instance.mesh;
  return std::make_shared<const Model>(
      procedural::generate_model(instance.generator, instance.seed));
}

}  // namespace kinsim
