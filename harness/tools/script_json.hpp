#pragma once
/// JSON embedded in an HTML page's <script> element: the text can never end the element early
/// (a `</script>` in a name) nor be read as markup, and every number survives JavaScript.

#include <string>

#include <nlohmann/json.hpp>

namespace kinsim::harness {

/// `value` as JSON text with `<`, `>` and `&` written as \u003c, \u003e, \u0026 (JSON.parse
/// reads them back as the same characters), and integers beyond 2^53, which a JavaScript number
/// would round (noise seeds are 64-bit), as strings of their digits.
std::string json_for_script(const nlohmann::json& value);

}  // namespace kinsim::harness
