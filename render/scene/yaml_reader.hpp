#pragma once
/// Typed values out of yaml-cpp nodes for every YAML file kinsim reads (scenes, dataset specs):
/// each failure is a SceneError whose what() is one line, "<file>:<line>: <cause>".

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "render/scene/scene_spec.hpp"

namespace kinsim {

/// One file's reader: every failure names that file and the offending node's line.
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& cause) const {
    const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    fail_at(line, cause);
  }
  [[noreturn]] void fail_at(int line, const std::string& cause) const {
    std::ostringstream msg;
    msg << file_;
    if (line > 0) msg << ":" << line;
    msg << ": " << cause;
    throw SceneError(msg.str());
  }

  /// Rejects keys outside `allowed`: a typo must never be silently ignored.
  void check_keys(const YAML::Node& map, const std::string& what,
                  std::initializer_list<const char*> allowed) const {
    if (!map.IsMap()) fail(map, what + " must be a mapping");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail(kv.first, "unknown key '" + key + "' in " + what + " (expected one of: " + list + ")");
      }
    }
  }

  double number(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a number");
    double v;
    if (!YAML::convert<double>::decode(node, v) || !std::isfinite(v))
      fail(node, what + " must be a finite number, got '" + node.Scalar() + "'");
    return v;
  }
  double positive(const YAML::Node& node, const std::string& what) const {
    const double v = number(node, what);
    if (!(v > 0)) fail(node, what + " must be > 0, got " + node.Scalar());
    return v;
  }
  long long integer(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be an integer");
    long long v;
    if (!YAML::convert<long long>::decode(node, v))
      fail(node, what + " must be an integer, got '" + node.Scalar() + "'");
    return v;
  }
  bool boolean(const YAML::Node& node, const std::string& what) const {
    bool v;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v))
      fail(node,
           what + " must be true or false, got '" + (node.IsScalar() ? node.Scalar() : "") + "'");
    return v;
  }
  std::string string(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a string");
    return node.Scalar();
  }
  Eigen::VectorXd vector(const YAML::Node& node, const std::string& what, int n) const {
    if (!node.IsSequence() || static_cast<int>(node.size()) != n)
      fail(node, what + " must be a list of " + std::to_string(n) + " numbers");
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = number(node[i], what);
    return v;
  }
  Eigen::Vector3d vec3(const YAML::Node& node, const std::string& what) const {
    return vector(node, what, 3);
  }

 private:
  std::string file_;
};

/// Parses one YAML document with `parse(root)`; a malformed document or a yaml-cpp error
/// during parsing becomes a SceneError "<display_name>:<line>: <cause>".
template <typename Parse>
auto parse_yaml_document(const std::string& yaml, const std::string& display_name, Parse&& parse) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    std::ostringstream msg;
    msg << display_name << ":" << e.mark.line + 1 << ": malformed YAML: " << e.msg;
    throw SceneError(msg.str());
  }
  try {
    return parse(root);
  } catch (const YAML::Exception& e) {
    std::ostringstream msg;
    msg << display_name << ":" << e.mark.line + 1 << ": " << e.msg;
    throw SceneError(msg.str());
  }
}

/// The whole text of a YAML file; `kind` ("scene file", "dataset spec") names it in errors.
inline std::string read_yaml_file(const std::filesystem::path& file, const std::string& kind) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(file.string() + ": cannot open " + kind + " (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(file.string() + ": cannot read " + kind);
  return text.str();
}

}  // namespace kinsim
