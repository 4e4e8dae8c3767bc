/// YAML scene files to SceneSpec. Every value is checked once here, with the file and line of
/// the offending node, so the rest of the renderer can assume a valid scene.

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/numbers.hpp"
#include "render/scene/noise_loader.hpp"
#include "render/scene/scene_spec.hpp"
#include "render/scene/yaml_reader.hpp"

namespace kinsim {

const char* shape_type_name(ShapeSpec::Type type) {
  switch (type) {
    case ShapeSpec::Type::kPlane:
      return "plane";
    case ShapeSpec::Type::kBox:
      return "box";
    case ShapeSpec::Type::kSphere:
      return "sphere";
    case ShapeSpec::Type::kCylinder:
      return "cylinder";
    case ShapeSpec::Type::kCone:
      return "cone";
    case ShapeSpec::Type::kTorus:
      return "torus";
  }
  return "?";
}

Eigen::Isometry3d look_at_pose(const Eigen::Vector3d& position, const Eigen::Vector3d& look_at,
                               const Eigen::Vector3d& up) {
  const Eigen::Vector3d forward = look_at - position;
  if (forward.norm() < 1e-9) throw std::invalid_argument("look_at equals position");
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d right = z.cross(up);
  if (right.norm() < 1e-9) throw std::invalid_argument("up is parallel to the viewing direction");
  const Eigen::Vector3d x = right.normalized();
  const Eigen::Vector3d y = z.cross(x);  // image down
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = y;
  pose.linear().col(2) = z;
  pose.translation() = position;
  return pose;
}

namespace {

/// The largest coordinate a scene may place anything at, metres.
constexpr double kMaxCoordinate = 1e4;

Eigen::Quaterniond rpy_deg(const Eigen::Vector3d& rpy) {
  constexpr double kDeg = kPi / 180.0;
  // R = Rz(yaw) * Ry(pitch) * Rx(roll): rotate about x, then y, then z (fixed axes).
  return Eigen::AngleAxisd(rpy.z() * kDeg, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(rpy.y() * kDeg, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy.x() * kDeg, Eigen::Vector3d::UnitX());
}

/// Rotation from ROS camera_link (x forward, y left, z up) to the optical frame.
const Eigen::Matrix3d& body_from_optical() {
  static const Eigen::Matrix3d m = (Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();
  return m;
}

class SceneParser {
 public:
  SceneParser(std::string file, std::filesystem::path base_dir)
      : in_(file), base_dir_(std::move(base_dir)) {
    spec_.file = std::move(file);
    spec_.base_dir = base_dir_;
  }

  SceneSpec parse(const YAML::Node& root) {
    if (!root.IsDefined() || root.IsNull()) in_.fail_at(0, "empty scene file");
    in_.check_keys(
        root, "the scene",
        {"description", "sensor", "seed", "frames", "fps", "noise", "camera", "objects"});
    if (root["sensor"]) spec_.sensor = sensor(root["sensor"]);
    if (root["seed"]) {
      const long long seed = in_.integer(root["seed"], "seed");
      if (seed < 0) in_.fail(root["seed"], "seed must be >= 0");
      spec_.seed = static_cast<std::uint64_t>(seed);
    }
    if (root["frames"]) {
      const long long frames = in_.integer(root["frames"], "frames");
      if (frames < 1 || frames > 10'000'000) in_.fail(root["frames"], "frames must be >= 1");
      spec_.frames = static_cast<int>(frames);
    }
    if (root["fps"]) spec_.fps = in_.positive(root["fps"], "fps");
    if (root["noise"]) spec_.noise = noise(root["noise"]);
    if (root["camera"])
      spec_.camera = camera(root["camera"]);
    else
      spec_.camera.trajectory = Trajectory(look_at_pose({0, 0, 1}, {1, 0, 1}, {0, 0, 1}));
    if (root["objects"]) {
      const YAML::Node objs = root["objects"];
      if (objs.IsNull()) return spec_;
      if (!objs.IsSequence()) in_.fail(objs, "objects must be a list");
      for (const auto& o : objs) spec_.objects.push_back(object(o, spec_.objects.size()));
    }
    return spec_;
  }

 private:
  SensorModel sensor(const YAML::Node& node) {
    if (node.IsScalar()) {
      auto preset = SensorModel::preset(node.Scalar());
      if (!preset)
        in_.fail(node, "unknown sensor '" + node.Scalar() +
                           "' (expected kinect-vga, kinect-qvga or a mapping)");
      return *preset;
    }
    in_.check_keys(node, "sensor",
                   {"preset", "width", "height", "fx", "fy", "cx", "cy", "baseline", "min_range",
                    "max_range"});
    SensorModel s = SensorModel::kinect_vga();
    if (node["preset"]) s = sensor(node["preset"]);
    s.name = "custom";
    auto set = [&](const char* key, double& v) {
      if (node[key]) v = in_.number(node[key], std::string("sensor.") + key);
    };
    auto set_int = [&](const char* key, int& v) {
      if (!node[key]) return;
      const long long x = in_.integer(node[key], std::string("sensor.") + key);
      if (x <= 0 || x > 16384)
        in_.fail(node[key],
                 std::string("sensor.") + key + " must be in 1..16384, got " + node[key].Scalar());
      v = static_cast<int>(x);
    };
    set_int("width", s.width);
    set_int("height", s.height);
    // A frame holds some 60 bytes a pixel; beyond 4K it no longer fits a workstation's memory.
    constexpr long long kMaxPixels = 3840LL * 2160;
    if (static_cast<long long>(s.width) * s.height > kMaxPixels) {
      in_.fail(node, "sensor: width x height must be at most 8294400 pixels (3840 x 2160)");
    }
    s.cx = (s.width - 1) / 2.0;  // principal point at the centre unless given
    s.cy = (s.height - 1) / 2.0;
    set("fx", s.fx);
    set("fy", s.fy);
    set("cx", s.cx);
    set("cy", s.cy);
    set("baseline", s.baseline);
    set("min_range", s.min_range);
    set("max_range", s.max_range);
    const std::string why = s.validate();
    if (!why.empty()) in_.fail(node, "sensor: " + why);
    return s;
  }

  NoiseConfig noise(const YAML::Node& node) { return parse_noise(node, in_, base_dir_); }

  static std::string format_number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

  /// A point of the world: beyond 10 km a float keeps no millimetres, and Embree takes no ray
  /// from beyond about 1e18 m.
  Eigen::Vector3d coordinates(const YAML::Node& node, const std::string& what) const {
    const Eigen::Vector3d p = in_.vec3(node, what);
    if (!(p.cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
      in_.fail(node, what + " must lie within 10000 m of the origin");
    }
    return p;
  }

  /// {position, rotation_deg} for objects; cameras may also use look_at and up.
  Keyframe pose(const YAML::Node& node, const std::string& what, bool camera, bool keyed,
                const Keyframe& base) {
    if (camera)
      in_.check_keys(
          node, what,
          keyed
              ? std::initializer_list<const char*>{"t", "position", "look_at", "up", "rotation_deg"}
              : std::initializer_list<const char*>{"position", "look_at", "up", "rotation_deg"});
    else
      in_.check_keys(node, what,
                     keyed ? std::initializer_list<const char*>{"t", "position", "rotation_deg"}
                           : std::initializer_list<const char*>{"position", "rotation_deg"});
    Keyframe k = base;
    if (keyed) {
      if (!node["t"]) in_.fail(node, what + " needs a time t");
      k.t = in_.number(node["t"], what + ".t");
    }
    if (node["position"]) k.position = coordinates(node["position"], what + ".position");
    if (node["look_at"] && node["rotation_deg"])
      in_.fail(node, what + ": give either look_at or rotation_deg, not both");
    if (node["up"] && !node["look_at"]) in_.fail(node["up"], what + ": up needs look_at");
    if (node["rotation_deg"]) {
      Eigen::Quaterniond q = rpy_deg(in_.vec3(node["rotation_deg"], what + ".rotation_deg"));
      // A camera's rotation_deg turns its body frame (x forward, z up), as ROS does.
      if (camera) q = q * Eigen::Quaterniond(body_from_optical());
      k.rotation = q;
    } else if (node["look_at"]) {
      const Eigen::Vector3d target = coordinates(node["look_at"], what + ".look_at");
      const Eigen::Vector3d up =
          node["up"] ? in_.vec3(node["up"], what + ".up") : Eigen::Vector3d::UnitZ();
      try {
        k.rotation = Eigen::Quaterniond(look_at_pose(k.position, target, up).rotation());
      } catch (const std::invalid_argument& e) {
        in_.fail(node, what + ": " + e.what());
      }
    }
    return k;
  }

  Trajectory trajectory(const YAML::Node& node, const std::string& what, bool camera,
                        const Keyframe& base) {
    if (!node.IsSequence()) in_.fail(node, what + " must be a list of keyframes");
    if (node.size() == 0) return Trajectory(std::vector<Keyframe>{base});
    std::vector<Keyframe> keys;
    Keyframe prev = base;
    for (std::size_t i = 0; i < node.size(); ++i) {
      // A keyframe without a position or rotation keeps the previous one's.
      Keyframe k = pose(node[i], what + "[" + std::to_string(i) + "]", camera, true, prev);
      if (!keys.empty() && !(k.t > keys.back().t))
        in_.fail(node[i], what + ": keyframe times must increase");
      keys.push_back(k);
      prev = k;
    }
    return Trajectory(std::move(keys));
  }

  CameraSpec camera(const YAML::Node& node) {
    in_.check_keys(node, "camera", {"pose", "trajectory"});
    Keyframe base;
    base.position = {0, 0, 1};
    base.rotation = Eigen::Quaterniond(look_at_pose({0, 0, 1}, {1, 0, 1}, {0, 0, 1}).rotation());
    if (node["pose"]) base = pose(node["pose"], "camera.pose", true, false, base);
    CameraSpec c;
    c.trajectory = node["trajectory"]
                       ? trajectory(node["trajectory"], "camera.trajectory", true, base)
                       : Trajectory(std::vector<Keyframe>{base});
    return c;
  }

  ShapeSpec shape(const YAML::Node& node, const std::string& what) {
    if (!node.IsMap() || !node["type"]) in_.fail(node, what + " needs a type");
    const std::string type = in_.string(node["type"], what + ".type");
    ShapeSpec s;
    auto need = [&](const char* key) -> YAML::Node {
      if (!node[key]) in_.fail(node, what + " (" + type + ") needs " + key);
      return node[key];
    };
    auto positive_vec = [&](const YAML::Node& n, int count) {
      Eigen::VectorXd v = in_.vector(n, what + ".size", count);
      for (int i = 0; i < count; ++i)
        if (!(v[i] > 0)) in_.fail(n, what + ".size must be > 0 in every axis");
      return v;
    };
    if (type == "plane") {
      in_.check_keys(node, what, {"type", "size"});
      const Eigen::VectorXd v = positive_vec(need("size"), 2);
      s.type = ShapeSpec::Type::kPlane;
      s.size = {v[0], v[1], 0.0};
    } else if (type == "box") {
      in_.check_keys(node, what, {"type", "size"});
      s.type = ShapeSpec::Type::kBox;
      s.size = positive_vec(need("size"), 3);
    } else if (type == "sphere") {
      in_.check_keys(node, what, {"type", "radius"});
      s.type = ShapeSpec::Type::kSphere;
      s.radius = in_.positive(need("radius"), what + ".radius");
    } else if (type == "cylinder" || type == "cone") {
      in_.check_keys(node, what, {"type", "radius", "height"});
      s.type = type == "cone" ? ShapeSpec::Type::kCone : ShapeSpec::Type::kCylinder;
      s.radius = in_.positive(need("radius"), what + ".radius");
      s.height = in_.positive(need("height"), what + ".height");
    } else if (type == "torus") {
      in_.check_keys(node, what, {"type", "major_radius", "minor_radius"});
      s.type = ShapeSpec::Type::kTorus;
      s.major_radius = in_.positive(need("major_radius"), what + ".major_radius");
      s.minor_radius = in_.positive(need("minor_radius"), what + ".minor_radius");
    } else {
      in_.fail(node["type"], "unknown shape type '" + type +
                                 "' (expected plane, box, sphere, cylinder, cone or torus)");
    }
    return s;
  }

  ObjectSpec object(const YAML::Node& node, std::size_t index) {
    const std::string fallback = "objects[" + std::to_string(index) + "]";
    in_.check_keys(node, fallback,
                   {"name", "class", "shape", "mesh", "scale", "color", "ir_reflectance", "pose",
                    "trajectory"});
    ObjectSpec o;
    o.line = node.Mark().line + 1;
    o.name = node["name"] ? in_.string(node["name"], fallback + ".name") : fallback;
    const std::string what = "object '" + o.name + "'";
    for (const auto& other : spec_.objects)
      if (other.name == o.name) in_.fail(node["name"], "duplicate object name '" + o.name + "'");
    if (node["shape"] && node["mesh"])
      in_.fail(node, what + ": give either shape or mesh, not both");
    if (node["shape"]) {
      o.shape = shape(node["shape"], what + ".shape");
    } else if (node["mesh"]) {
      std::filesystem::path p = in_.string(node["mesh"], what + ".mesh");
      o.mesh = p.is_absolute() ? p : (base_dir_ / p).lexically_normal();
    } else {
      in_.fail(node, what + " needs a shape or a mesh");
    }
    o.class_name = node["class"] ? in_.string(node["class"], what + ".class")
                   : o.shape     ? shape_type_name(o.shape->type)
                                 : "object";
    if (o.class_name.empty()) in_.fail(node["class"], what + ".class must not be empty");
    if (node["scale"]) {
      const YAML::Node s = node["scale"];
      o.scale = s.IsSequence() ? in_.vec3(s, what + ".scale")
                               : Eigen::Vector3d::Constant(in_.number(s, what + ".scale"));
      if (!(o.scale.minCoeff() >= 1e-6 && o.scale.maxCoeff() <= 1e6)) {
        in_.fail(s, what + ".scale must be in 1e-6..1e6");
      }
    }
    if (node["color"]) {
      const Eigen::Vector3d c = in_.vec3(node["color"], what + ".color");
      if (c.minCoeff() < 0 || c.maxCoeff() > 255)
        in_.fail(node["color"], what + ".color must be three values in 0..255");
      o.color = Rgb8{static_cast<std::uint8_t>(std::lround(c.x())),
                     static_cast<std::uint8_t>(std::lround(c.y())),
                     static_cast<std::uint8_t>(std::lround(c.z()))};
    }
    if (node["ir_reflectance"]) {
      const double r = in_.number(node["ir_reflectance"], what + ".ir_reflectance");
      if (!(r >= 0 && r <= 1))
        in_.fail(node["ir_reflectance"], what + ".ir_reflectance must be in [0, 1], got " +
                                             node["ir_reflectance"].Scalar());
      o.ir_reflectance = r;
    }
    Keyframe base;
    if (node["pose"]) base = pose(node["pose"], what + ".pose", false, false, base);
    o.trajectory = node["trajectory"]
                       ? trajectory(node["trajectory"], what + ".trajectory", false, base)
                       : Trajectory(std::vector<Keyframe>{base});
    return o;
  }

  YamlReader in_;
  std::filesystem::path base_dir_;
  SceneSpec spec_;
};

}  // namespace

SceneSpec parse_scene(const std::string& yaml, const std::string& display_name,
                      const std::filesystem::path& base_dir) {
  return parse_yaml_document(yaml, display_name, [&](const YAML::Node& root) {
    return SceneParser(display_name, base_dir).parse(root);
  });
}

SceneSpec load_scene(const std::filesystem::path& file) {
  return parse_scene(read_yaml_file(file, "scene file"), file.string(), file.parent_path());
}

}  // namespace kinsim
