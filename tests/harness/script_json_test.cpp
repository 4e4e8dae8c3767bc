/// JSON for a page's <script>: nothing in a string can end the element, and JSON.parse reads
/// back exactly what was written (64-bit integers as their digits).

#include <gtest/gtest.h>

#include <cstdint>

#include <nlohmann/json.hpp>

#include "harness/tools/script_json.hpp"

namespace {

using kinsim::harness::json_for_script;
using nlohmann::json;

TEST(ScriptJson, MarkupCharactersAreEscapedAndReadBackUnchanged) {
  const json v = {{"name", "</script><!-- & -->"}, {"n", 3}};
  const std::string text = json_for_script(v);
  EXPECT_EQ(text.find_first_of("<>&"), std::string::npos) << text;
  EXPECT_NE(text.find("\\u003c/script\\u003e"), std::string::npos) << text;
  EXPECT_EQ(json::parse(text), v);
}

TEST(ScriptJson, IntegersJavaScriptWouldRoundBecomeStrings) {
  const json v = {{"seed", std::uint64_t{6694087444677253976u}},
                  {"small", 9007199254740992},
                  {"negative", std::int64_t{-9007199254740993}},
                  {"list", {std::uint64_t{18446744073709551615u}, 1.5}}};
  const json back = json::parse(json_for_script(v));
  EXPECT_EQ(back["seed"], "6694087444677253976");
  EXPECT_EQ(back["small"], 9007199254740992);  // 2^53 itself is exact
  EXPECT_EQ(back["negative"], "-9007199254740993");
  EXPECT_EQ(back["list"][0], "18446744073709551615");
  EXPECT_EQ(back["list"][1], 1.5);
}

}  // namespace
