#pragma once
/// Typed values out of yaml-cpp nodes for every YAML file kinsim reads (scenes, dataset specs):
/// each failure is a SceneError whose what() is one line, "<file>:<line>: <cause>".

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "render/scene/scene_spec.hpp"

namespace kinsim {

/// A cause fit for one line: control characters (a quoted key's newline, yaml-cpp quoting the
/// character it stopped at) escaped, and at most 300 characters.
inline std::string one_line_cause(const std::string& cause) {
  std::string out;
  for (unsigned char c : cause) {
    if (out.size() >= 300) return out + " ...";
    if (c == '\n') {
      out += "\\n";
    } else if (c < 0x20 || c == 0x7f) {
      static const char* const kHex = "0123456789abcdef";
      out += std::string("\\x") + kHex[c >> 4] + kHex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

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
    msg << ": " << one_line_cause(cause);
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

namespace yaml_detail {

[[noreturn]] inline void fail_at(const std::string& file, const YAML::Mark& mark,
                                 const std::string& cause) {
  std::ostringstream msg;
  msg << file;
  if (mark.line >= 0) msg << ":" << mark.line + 1;
  msg << ": " << one_line_cause(cause);
  throw SceneError(msg.str());
}

/// What yaml-cpp accepts but a kinsim file must not hold: keys that are not plain scalars (a
/// typo's "? [a, b]") and a key given twice, whose second value yaml-cpp would silently drop.
inline void check_tree(const YAML::Node& node, const std::string& file, int depth = 0) {
  if (depth > 64) fail_at(file, node.Mark(), "nested deeper than 64 levels");
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) check_tree(item, file, depth + 1);
  } else if (node.IsMap()) {
    std::vector<std::string> keys;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) fail_at(file, kv.first.Mark(), "a key must be a plain name");
      const std::string& key = kv.first.Scalar();
      if (std::find(keys.begin(), keys.end(), key) != keys.end()) {
        fail_at(file, kv.first.Mark(), "key '" + key + "' given twice");
      }
      keys.push_back(key);
      check_tree(kv.second, file, depth + 1);
    }
  }
}

}  // namespace yaml_detail

/// The line of a second document's start, or 0. Found in the text: yaml-cpp's LoadAll loops for
/// ever on some malformed input (a leading ','), so documents are not counted by loading them.
/// A line starting "---" after content, or content after a "..." line, starts another document;
/// at column 0 neither can be part of a block scalar, whose lines are indented.
inline int second_document_line(const std::string& yaml) {
  bool content = false, ended = false;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < yaml.size()) {
    const std::size_t end = std::min(yaml.find('\n', pos), yaml.size());
    const std::string line = yaml.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    const bool marker = line.rfind("---", 0) == 0 &&
                        (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
    const std::size_t first = line.find_first_not_of(" \t\r");
    const bool blank = first == std::string::npos || line[first] == '#';
    if (marker) {
      if (content || ended) return line_no;
      content = line.find_first_not_of(" \t\r", 3) != std::string::npos &&
                line[line.find_first_not_of(" \t\r", 3)] != '#';
    } else if (line.rfind("...", 0) == 0 &&
               line.find_first_not_of(" \t\r", 3) == std::string::npos) {
      ended = true;
    } else if (!blank && line[0] != '%') {
      if (ended) return line_no;
      content = true;
    }
  }
  return 0;
}

/// Parses one YAML document with `parse(root)`; a malformed document, a second document, a
/// duplicate key or a yaml-cpp error during parsing becomes a SceneError
/// "<display_name>:<line>: <cause>".
template <typename Parse>
auto parse_yaml_document(const std::string& yaml, const std::string& display_name, Parse&& parse) {
  if (const int line = second_document_line(yaml)) {
    YAML::Mark mark;
    mark.line = line - 1;
    yaml_detail::fail_at(display_name, mark, "a second YAML document ('---'); a file holds one");
  }
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    yaml_detail::fail_at(display_name, e.mark, "malformed YAML: " + e.msg);
  }
  yaml_detail::check_tree(root, display_name);
  try {
    return parse(root);
  } catch (const YAML::Exception& e) {
    yaml_detail::fail_at(display_name, e.mark, e.msg);
  }
}

/// The whole text of a YAML file; `kind` ("scene file", "dataset spec") names it in errors.
inline std::string read_yaml_file(const std::filesystem::path& file, const std::string& kind) {
  constexpr std::uintmax_t kMaxBytes = 16u << 20;
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw SceneError(file.string() + ": is a directory, not a " + kind);
  }
  if (std::filesystem::exists(file, ec) && !std::filesystem::is_regular_file(file, ec)) {
    throw SceneError(file.string() + ": not a regular file");  // a FIFO or device never ends
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(file.string() + ": cannot open " + kind + " (missing or unreadable)");
  if (std::filesystem::file_size(file, ec) > kMaxBytes) {
    throw SceneError(file.string() + ": " + kind + " larger than 16 MiB");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(file.string() + ": cannot read " + kind);
  return text.str();
}

}  // namespace kinsim
