#include "harness/tools/script_json.hpp"

#include <cstdint>

namespace kinsim::harness {

namespace {

using nlohmann::json;

/// 2^53: the last integer every JavaScript number holds exactly.
constexpr std::uint64_t kExactInJs = std::uint64_t{1} << 53;

json exact_in_js(const json& v) {
  if (v.is_object() || v.is_array()) {
    json out = v;
    for (auto& item : out) item = exact_in_js(item);
    return out;
  }
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > kExactInJs) return v.dump();
  if (v.is_number_integer() && !v.is_number_unsigned()) {
    const std::int64_t i = v.get<std::int64_t>();
    if (i > std::int64_t(kExactInJs) || i < -std::int64_t(kExactInJs)) return v.dump();
  }
  return v;
}

}  // namespace

std::string json_for_script(const json& value) {
  const std::string text = exact_in_js(value).dump(-1, ' ', false, json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    // Outside strings JSON has none of these characters, so replacing all of them is exact.
    if (c == '<')
      out += "\\u003c";
    else if (c == '>')
      out += "\\u003e";
    else if (c == '&')
      out += "\\u0026";
    else
      out += c;
  }
  return out;
}

}  // namespace kinsim::harness
