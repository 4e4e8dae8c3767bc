#include "render/scene/noise_loader.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <sstream>

namespace kinsim {

namespace {

constexpr double kBig = 1e9;

/// The shortest decimal that reads back to `v` (15 significant digits where they suffice).
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// Reads one stage mapping's keys into a config, each with its range.
class StageReader {
 public:
  StageReader(const YamlReader& in, const YAML::Node& node, std::string what)
      : in_(in), node_(node), what_(std::move(what)) {}

  void number(const char* key, double& v, double lo, double hi) const {
    const YAML::Node n = node_[key];
    if (!n) return;
    const std::string name = what_ + "." + key;
    v = in_.number(n, name);
    if (!(v >= lo && v <= hi))
      in_.fail(n, name + " must be in [" + format_number(lo) + ", " + format_number(hi) +
                      "], got " + n.Scalar());
  }
  void positive(const char* key, double& v) const {
    if (node_[key]) v = in_.positive(node_[key], what_ + "." + key);
  }
  void integer(const char* key, int& v, long long lo, long long hi, bool odd = false) const {
    const YAML::Node n = node_[key];
    if (!n) return;
    const std::string name = what_ + "." + key;
    const long long x = in_.integer(n, name);
    if (x < lo || x > hi || (odd && x % 2 == 0))
      in_.fail(n, name + " must be " + (odd ? "odd, " : "") + std::to_string(lo) + ".." +
                      std::to_string(hi) + ", got " + n.Scalar());
    v = int(x);
  }
  void flag(const char* key, bool& v) const {
    if (node_[key]) v = in_.boolean(node_[key], what_ + "." + key);
  }
  void seed(const char* key, std::uint64_t& v) const {
    const YAML::Node n = node_[key];
    if (!n) return;
    const long long x = in_.integer(n, what_ + "." + key);
    if (x < 0) in_.fail(n, what_ + "." + key + " must be >= 0, got " + n.Scalar());
    v = std::uint64_t(x);
  }

 private:
  const YamlReader& in_;
  const YAML::Node& node_;
  std::string what_;
};

/// Calls read(stage) for the stage mapping `key` of `node` after checking its keys.
void stage(const YamlReader& in, const YAML::Node& node, const char* key,
           std::initializer_list<const char*> keys,
           const std::function<void(const StageReader&)>& read) {
  const YAML::Node n = node[key];
  if (!n) return;
  const std::string what = std::string("noise.") + key;
  in.check_keys(n, what, keys);
  read(StageReader(in, n, what));
}

void read_pixel_stages(const YamlReader& in, const YAML::Node& node, NoiseConfig& c) {
  stage(in, node, "shadow", {"enabled"},
        [&](const StageReader& s) { s.flag("enabled", c.shadow.enabled); });
  stage(in, node, "lateral", {"enabled", "sigma_px", "method"}, [&](const StageReader& s) {
    s.flag("enabled", c.lateral.enabled);
    s.number("sigma_px", c.lateral.sigma_px, 0, 100);
  });
  const YAML::Node lateral = node["lateral"];
  if (lateral && lateral.IsMap() && lateral["method"]) {
    const YAML::Node m = lateral["method"];
    const std::string name = in.string(m, "noise.lateral.method");
    if (name == "resample")
      c.lateral.method = LateralJitterConfig::Method::kResample;
    else if (name == "recast")
      c.lateral.method = LateralJitterConfig::Method::kRecast;
    else
      in.fail(m, "unknown noise.lateral.method '" + name + "' (expected resample or recast)");
  }
  stage(in, node, "axial",
        {"enabled", "base", "quadratic", "z_offset", "angular", "correlation_px"},
        [&](const StageReader& s) {
          s.flag("enabled", c.axial.enabled);
          s.number("base", c.axial.base, 0, kBig);
          s.number("quadratic", c.axial.quadratic, 0, kBig);
          s.number("z_offset", c.axial.z_offset, -kBig, kBig);
          s.number("angular", c.axial.angular, 0, kBig);
          s.integer("correlation_px", c.axial.correlation_px, 1, 63, /*odd=*/true);
        });
  stage(in, node, "quantization", {"enabled", "steps_per_px", "depth_unit"},
        [&](const StageReader& s) {
          s.flag("enabled", c.quantization.enabled);
          s.number("steps_per_px", c.quantization.steps_per_px, 1, 256);
          s.number("depth_unit", c.quantization.depth_unit, 0, 1);
        });
  stage(in, node, "dropout",
        {"enabled", "range", "grazing_deg", "grazing_ramp_deg", "window_px", "min_consistent",
         "jump_px"},
        [&](const StageReader& s) {
          s.flag("enabled", c.dropout.enabled);
          s.flag("range", c.dropout.range);
          s.number("grazing_deg", c.dropout.grazing_deg, 1e-9, 90);
          s.number("grazing_ramp_deg", c.dropout.grazing_ramp_deg, 0, 89);
          s.integer("window_px", c.dropout.window_px, 1, 63, /*odd=*/true);
          s.number("min_consistent", c.dropout.min_consistent, 0, 1);
          s.positive("jump_px", c.dropout.jump_px);
        });
}

void read_structured_light(const YamlReader& in, const YAML::Node& node, NoiseConfig& c) {
  stage(in, node, "pattern", {"device_seed", "dot_density", "dot_sigma_px", "registration_gain"},
        [&](const StageReader& s) {
          s.seed("device_seed", c.pattern.device_seed);
          s.number("dot_density", c.pattern.dot_density, 0.01, 1);
          s.number("dot_sigma_px", c.pattern.dot_sigma_px, 0.2, 4);
          s.number("registration_gain", c.pattern.registration_gain, 0, 20);
        });
  stage(in, node, "ir",
        {"ambient", "speckle_contrast", "read_noise", "shot_noise", "blur_sigma_px"},
        [&](const StageReader& s) {
          s.number("ambient", c.ir.ambient, 0, 100);
          s.number("speckle_contrast", c.ir.speckle_contrast, 0, 2);
          s.number("read_noise", c.ir.read_noise, 0, 10);
          s.number("shot_noise", c.ir.shot_noise, 0, 10);
          s.number("blur_sigma_px", c.ir.blur_sigma_px, 0, 4);
        });
  stage(in, node, "matcher",
        {"window_px", "reference_depth", "search_margin_px", "min_score", "uniqueness",
         "min_contrast"},
        [&](const StageReader& s) {
          s.integer("window_px", c.matcher.window_px, 3, 31, /*odd=*/true);
          s.number("reference_depth", c.matcher.reference_depth, 0.3, 10);
          s.integer("search_margin_px", c.matcher.search_margin_px, 2, 16);
          s.number("min_score", c.matcher.min_score, -1, 1);
          s.number("uniqueness", c.matcher.uniqueness, 0, 1);
          s.number("min_contrast", c.matcher.min_contrast, 0, 10);
        });
  stage(in, node, "distortion", {"enabled", "amplitude_px", "scale_px"}, [&](const StageReader& s) {
    s.flag("enabled", c.distortion.enabled);
    s.number("amplitude_px", c.distortion.amplitude_px, 0, 2);
    s.number("scale_px", c.distortion.scale_px, 4, 1000);
  });
}

NoiseConfig preset_named(const YAML::Node& node, const YamlReader& in) {
  const std::string model = in.string(node, "noise");
  const auto preset = NoiseConfig::preset(model);
  if (!preset)
    in.fail(node, "unknown noise model '" + model +
                      "' (expected none, kinect, kinect-fast or kinect-white)");
  return *preset;
}

}  // namespace

NoiseConfig parse_noise(const YAML::Node& node, const YamlReader& in,
                        const std::filesystem::path& base_dir) {
  if (!node.IsMap()) return preset_named(node, in);
  in.check_keys(node, "noise",
                {"model", "profile", "matching_width", "shadow", "lateral", "axial", "quantization",
                 "dropout", "pattern", "ir", "matcher", "distortion"});
  NoiseConfig c;
  if (node["profile"] && node["model"])
    in.fail(node["model"], "noise takes a model or a profile, not both");
  if (node["profile"]) {
    std::filesystem::path file = in.string(node["profile"], "noise.profile");
    if (file.is_relative()) file = base_dir / file;
    c = load_noise_profile(file);
    c.profile = file.string();
  } else if (node["model"]) {
    c = preset_named(node["model"], in);
  } else {
    in.fail(node, "noise needs a model (none, kinect, kinect-fast or kinect-white) or a profile");
  }
  if (node["matching_width"]) {
    const long long w = in.integer(node["matching_width"], "noise.matching_width");
    if (w < 16 || w > 4096)
      in.fail(node["matching_width"],
              "noise.matching_width must be in 16..4096, got " + node["matching_width"].Scalar());
    c.matching_width = int(w);
  }
  read_pixel_stages(in, node, c);
  read_structured_light(in, node, c);
  const std::string why = c.validate();
  if (!why.empty()) in.fail(node, "noise: " + why);
  return c;
}

NoiseConfig load_noise_profile(const std::filesystem::path& file) {
  const std::string text = read_yaml_file(file, "noise profile");
  return parse_yaml_document(text, file.string(), [&](const YAML::Node& root) {
    const YamlReader in(file.string());
    if (!root.IsMap()) in.fail(root, "a noise profile must be a mapping with a model");
    if (root["profile"]) in.fail(root["profile"], "a noise profile cannot name another profile");
    return parse_noise(root, in, file.parent_path());
  });
}

std::string noise_profile_yaml(const NoiseConfig& c, const std::string& comment) {
  std::ostringstream o;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) o << "# " << line << "\n";
  auto on = [](bool b) { return b ? "true" : "false"; };
  o << "model: " << noise_model_name(c.model) << "\n";
  if (!c.enabled()) return o.str();
  o << "matching_width: " << num(c.matching_width) << "\n";
  o << "shadow: {enabled: " << on(c.shadow.enabled) << "}\n";
  o << "quantization: {enabled: " << on(c.quantization.enabled)
    << ", steps_per_px: " << num(c.quantization.steps_per_px)
    << ", depth_unit: " << num(c.quantization.depth_unit) << "}\n";
  o << "distortion: {enabled: " << on(c.distortion.enabled)
    << ", amplitude_px: " << num(c.distortion.amplitude_px)
    << ", scale_px: " << num(c.distortion.scale_px) << "}\n";
  o << "dropout: {enabled: " << on(c.dropout.enabled) << ", range: " << on(c.dropout.range)
    << ", grazing_deg: " << num(c.dropout.grazing_deg)
    << ", grazing_ramp_deg: " << num(c.dropout.grazing_ramp_deg)
    << ", window_px: " << num(c.dropout.window_px)
    << ", min_consistent: " << num(c.dropout.min_consistent)
    << ", jump_px: " << num(c.dropout.jump_px) << "}\n";
  if (c.model == NoiseConfig::Model::kKinect) {
    o << "pattern: {device_seed: " << std::to_string(c.pattern.device_seed)
      << ", dot_density: " << num(c.pattern.dot_density)
      << ", dot_sigma_px: " << num(c.pattern.dot_sigma_px)
      << ", registration_gain: " << num(c.pattern.registration_gain) << "}\n";
    o << "ir: {ambient: " << num(c.ir.ambient)
      << ", speckle_contrast: " << num(c.ir.speckle_contrast)
      << ", read_noise: " << num(c.ir.read_noise) << ", shot_noise: " << num(c.ir.shot_noise)
      << ", blur_sigma_px: " << num(c.ir.blur_sigma_px) << "}\n";
    o << "matcher: {window_px: " << num(c.matcher.window_px)
      << ", reference_depth: " << num(c.matcher.reference_depth)
      << ", search_margin_px: " << num(c.matcher.search_margin_px)
      << ", min_score: " << num(c.matcher.min_score)
      << ", uniqueness: " << num(c.matcher.uniqueness)
      << ", min_contrast: " << num(c.matcher.min_contrast) << "}\n";
  } else {
    o << "lateral: {enabled: " << on(c.lateral.enabled) << ", sigma_px: " << num(c.lateral.sigma_px)
      << ", method: " << lateral_method_name(c.lateral.method) << "}\n";
    o << "axial: {enabled: " << on(c.axial.enabled) << ", base: " << num(c.axial.base)
      << ", quadratic: " << num(c.axial.quadratic) << ", z_offset: " << num(c.axial.z_offset)
      << ", angular: " << num(c.axial.angular)
      << ", correlation_px: " << num(c.axial.correlation_px) << "}\n";
  }
  return o.str();
}

}  // namespace kinsim
