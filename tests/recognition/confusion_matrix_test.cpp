#include "recognition/evaluation/confusion_matrix.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace kinsim::recognition {
namespace {

TEST(ConfusionMatrix, CountsAndPerClassAccuracy) {
  ConfusionMatrix m({"chair", "table", "bookshelf"});
  for (int i = 0; i < 9; ++i) m.add(0, 0);
  m.add(0, 1);
  for (int i = 0; i < 3; ++i) m.add(1, 1);
  m.add(1, -1);  // rejected
  EXPECT_EQ(m.total(), 14u);
  EXPECT_EQ(m.count(0, 1), 1u);
  EXPECT_EQ(m.rejected(1), 1u);
  EXPECT_DOUBLE_EQ(m.class_accuracy(0), 0.9);
  EXPECT_DOUBLE_EQ(m.class_accuracy(1), 0.75);
  EXPECT_TRUE(std::isnan(m.class_accuracy(2)));
  EXPECT_DOUBLE_EQ(m.accuracy(), 12.0 / 14.0);
  const nlohmann::json j = m.per_class_accuracy_json();
  EXPECT_DOUBLE_EQ(j["chair"].get<double>(), 0.9);
  EXPECT_TRUE(j["bookshelf"].is_null());
  EXPECT_EQ(m.to_json()["matrix"][0][0], 9);
  const std::string md = m.to_markdown();
  EXPECT_NE(md.find("| chair | 9 | 1 | 0 | 0 | 90.0% |"), std::string::npos) << md;
  EXPECT_NE(md.find("rejected"), std::string::npos);
  EXPECT_THROW(m.add(3, 0), std::out_of_range);
}

}  // namespace
}  // namespace kinsim::recognition
