/// YAML dataset specs to DatasetSpec: unknown keys, wrong types and impossible values are
/// errors with the file and line, as for scenes.

#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "dataset/dataset_spec.hpp"
#include "dataset/folder_paths.hpp"
#include "procedural/procedural_model.hpp"
#include "render/scene/yaml_reader.hpp"

namespace kinsim {

const std::vector<double>& caran_azimuths_deg() {
  static const std::vector<double> a = {0,   30,  45,  60,  90,  120, 135, 150,
                                        180, 210, 225, 240, 270, 300, 315, 330};
  return a;
}

const std::vector<double>& caran_distances() {
  static const std::vector<double> d = {1.0, 2.0, 3.5};
  return d;
}

namespace {

class DatasetSpecParser {
 public:
  DatasetSpecParser(std::string file, std::filesystem::path base_dir)
      : in_(file), base_dir_(std::move(base_dir)) {
    spec_.file = std::move(file);
    spec_.base_dir = base_dir_;
  }

  DatasetSpec parse(const YAML::Node& root) {
    if (!root.IsDefined() || root.IsNull()) in_.fail_at(0, "empty dataset spec");
    in_.check_keys(root, "the dataset spec",
                   {"description", "seed", "sensors", "noise", "views", "floor", "room", "models"});
    if (root["description"]) spec_.description = in_.string(root["description"], "description");
    if (root["seed"]) {
      const long long seed = in_.integer(root["seed"], "seed");
      if (seed < 0) in_.fail(root["seed"], "seed must be >= 0");
      spec_.seed = static_cast<std::uint64_t>(seed);
    }
    if (root["sensors"]) spec_.sensors = sensors(root["sensors"]);
    std::string noise = "none";
    if (root["noise"]) noise = noise_name(root["noise"], "noise");
    if (root["views"]) spec_.views = views(root["views"]);
    if (root["floor"]) spec_.floor = in_.boolean(root["floor"], "floor");
    if (root["room"]) spec_.room = room(root["room"]);
    const YAML::Node models = root["models"];
    if (!models || models.IsNull() || (models.IsSequence() && models.size() == 0))
      in_.fail(models ? models : root, "models: the dataset needs at least one model");
    if (!models.IsSequence()) in_.fail(models, "models must be a list");
    std::set<std::string> names;
    for (std::size_t i = 0; i < models.size(); ++i)
      spec_.models.push_back(model(models[i], i, noise, names));
    for (std::size_t i = 0; i < spec_.models.size(); ++i) {
      if (!spec_.models[i].room) continue;
      if (!spec_.room)
        in_.fail(models[i]["room"], "models[" + std::to_string(i) +
                                        "].room: the spec has no room: section to place it in");
      for (double d : spec_.views.distances)
        if (d > spec_.room->half_extent - 0.3)
          in_.fail(root["room"], "room.half_extent: the view distance " + std::to_string(d) +
                                     " m must stay 0.3 m inside the walls");
    }
    return spec_;
  }

 private:
  std::string noise_name(const YAML::Node& node, const std::string& what) {
    const std::string n = in_.string(node, what);
    if (!NoiseConfig::preset(n))
      in_.fail(node,
               what + ": expected none, kinect, kinect-fast or kinect-white, got '" + n + "'");
    return n;
  }

  std::vector<SensorModel> sensors(const YAML::Node& node) {
    const auto one = [&](const YAML::Node& n) {
      const std::string name = in_.string(n, "sensors");
      auto s = SensorModel::preset(name);
      if (!s) in_.fail(n, "unknown sensor '" + name + "' (expected kinect-vga or kinect-qvga)");
      return *s;
    };
    if (node.IsScalar()) return {one(node)};
    if (!node.IsSequence() || node.size() == 0)
      in_.fail(node, "sensors must be a sensor name or a non-empty list of them");
    std::vector<SensorModel> out;
    for (const auto& n : node) {
      SensorModel s = one(n);
      for (const auto& o : out)
        if (o.name == s.name) in_.fail(n, "sensor '" + s.name + "' listed twice");
      out.push_back(s);
    }
    return out;
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& what, double lo,
                              double hi) {
    if (!node.IsSequence()) in_.fail(node, what + " must be a list of numbers");
    if (node.size() == 0) in_.fail(node, what + " is empty: the dataset would have no views");
    std::vector<double> out;
    for (const auto& n : node) {
      const double v = in_.number(n, what);
      if (!(v >= lo && v <= hi))
        in_.fail(n, what + ": " + n.Scalar() + " is outside [" + std::to_string(lo) + ", " +
                        std::to_string(hi) + "]");
      for (double o : out)
        if (o == v) in_.fail(n, what + ": " + n.Scalar() + " listed twice");
      out.push_back(v);
    }
    return out;
  }

  ViewSpec views(const YAML::Node& node) {
    in_.check_keys(node, "views", {"azimuths_deg", "distances", "sensor_height"});
    ViewSpec v;
    if (node["azimuths_deg"])
      v.azimuths_deg = numbers(node["azimuths_deg"], "views.azimuths_deg", 0.0, 359.999);
    if (node["distances"]) v.distances = numbers(node["distances"], "views.distances", 0.1, 50.0);
    if (node["sensor_height"]) {
      v.sensor_height = in_.positive(node["sensor_height"], "views.sensor_height");
      if (v.sensor_height > 10.0)
        in_.fail(node["sensor_height"], "views.sensor_height must be <= 10 m");
    }
    return v;
  }

  RoomSpec room(const YAML::Node& node) {
    in_.check_keys(node, "room",
                   {"half_extent", "wall_height", "furniture", "generators", "first_seed"});
    RoomSpec r;
    r.line = node.Mark().line + 1;
    if (node["half_extent"]) {
      r.half_extent = in_.positive(node["half_extent"], "room.half_extent");
      if (r.half_extent > 20) in_.fail(node["half_extent"], "room.half_extent must be <= 20 m");
    }
    if (node["wall_height"]) r.wall_height = in_.positive(node["wall_height"], "room.wall_height");
    if (node["furniture"]) {
      const long long n = in_.integer(node["furniture"], "room.furniture");
      if (n < 0 || n > 32) in_.fail(node["furniture"], "room.furniture must be in 0..32");
      r.furniture = static_cast<int>(n);
    }
    if (node["generators"]) {
      const YAML::Node g = node["generators"];
      if (!g.IsSequence() || g.size() == 0)
        in_.fail(g, "room.generators must be a non-empty list of generator names");
      r.generators.clear();
      for (const auto& n : g) {
        const std::string name = in_.string(n, "room.generators");
        if (!procedural::has_generator(name))
          in_.fail(n, "room.generators: unknown class '" + name + "'");
        r.generators.push_back(name);
      }
    }
    if (node["first_seed"]) {
      const long long s = in_.integer(node["first_seed"], "room.first_seed");
      if (s < 0) in_.fail(node["first_seed"], "room.first_seed must be >= 0");
      r.first_seed = static_cast<std::uint64_t>(s);
    }
    return r;
  }

  ModelEntry model(const YAML::Node& node, std::size_t index, const std::string& noise,
                   std::set<std::string>& names) {
    const std::string what = "models[" + std::to_string(index) + "]";
    in_.check_keys(node, what,
                   {"generator", "count", "first_seed", "mesh", "name", "class", "scale", "split",
                    "noise", "room"});
    ModelEntry m;
    m.line = node.Mark().line + 1;
    m.noise = node["noise"] ? noise_name(node["noise"], what + ".noise") : noise;
    if (node["split"]) m.split = in_.string(node["split"], what + ".split");
    if (node["room"]) m.room = in_.boolean(node["room"], what + ".room");
    if (node["generator"] && node["mesh"])
      in_.fail(node, what + ": give either generator or mesh, not both");
    if (node["generator"]) {
      m.generator = in_.string(node["generator"], what + ".generator");
      if (!procedural::has_generator(m.generator)) {
        std::string list;
        for (const auto& n : procedural::generator_names()) list += (list.empty() ? "" : ", ") + n;
        in_.fail(node["generator"],
                 "unknown class '" + m.generator + "' (generators: " + list + ")");
      }
      if (node["name"]) in_.fail(node["name"], what + ": name is for mesh files only");
      if (node["count"]) {
        const long long c = in_.integer(node["count"], what + ".count");
        if (c < 1 || c > 1'000'000) in_.fail(node["count"], what + ".count must be in 1..1000000");
        m.count = static_cast<int>(c);
      }
      if (node["first_seed"]) {
        const long long s = in_.integer(node["first_seed"], what + ".first_seed");
        if (s < 0) in_.fail(node["first_seed"], what + ".first_seed must be >= 0");
        m.first_seed = static_cast<std::uint64_t>(s);
      }
      m.class_name = m.generator;
      for (int k = 0; k < m.count; ++k) {
        const std::string key = m.generator + "-" + std::to_string(m.first_seed + k);
        if (!names.insert(key).second)
          in_.fail(node, what + ": instance " + key + " is already in the dataset");
      }
    } else if (node["mesh"]) {
      const std::filesystem::path p = in_.string(node["mesh"], what + ".mesh");
      m.mesh = p.is_absolute() ? p : (base_dir_ / p).lexically_normal();
      if (node["count"] || node["first_seed"])
        in_.fail(node, what + ": count and first_seed are for generators only");
      if (!node["class"]) in_.fail(node, what + ": a mesh needs its class");
      m.name = node["name"] ? in_.string(node["name"], what + ".name") : p.stem().string();
      if (!plain_file_name(m.name))
        in_.fail(node["name"] ? node["name"] : node,
                 what + ": name must be a plain file name of at most " +
                     std::to_string(kMaxInstanceName) + " characters, not '.' or '..'");
      if (!names.insert(m.name).second)
        in_.fail(node, what + ": instance " + m.name + " is already in the dataset");
    } else {
      in_.fail(node, what + " needs a generator or a mesh");
    }
    if (node["class"]) m.class_name = in_.string(node["class"], what + ".class");
    if (m.class_name.empty()) in_.fail(node["class"], what + ".class must not be empty");
    if (node["scale"]) {
      const YAML::Node s = node["scale"];
      m.scale = s.IsSequence() ? in_.vec3(s, what + ".scale")
                               : Eigen::Vector3d::Constant(in_.number(s, what + ".scale"));
      if (!(m.scale.minCoeff() >= 1e-6 && m.scale.maxCoeff() <= 1e6)) {
        in_.fail(s, what + ".scale must be in 1e-6..1e6");
      }
    }
    return m;
  }

  YamlReader in_;
  std::filesystem::path base_dir_;
  DatasetSpec spec_;
};

}  // namespace

DatasetSpec parse_dataset_spec(const std::string& yaml, const std::string& display_name,
                               const std::filesystem::path& base_dir) {
  return parse_yaml_document(yaml, display_name, [&](const YAML::Node& root) {
    DatasetSpec spec = DatasetSpecParser(display_name, base_dir).parse(root);
    spec.text = yaml;
    return spec;
  });
}

DatasetSpec load_dataset_spec(const std::filesystem::path& file) {
  return parse_dataset_spec(read_yaml_file(file, "dataset spec"), file.string(),
                            file.parent_path());
}

}  // namespace kinsim
