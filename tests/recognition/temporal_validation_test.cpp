#include "recognition/temporal/temporal_validation.hpp"

#include <gtest/gtest.h>

namespace kinsim::recognition {
namespace {

Observation at(float x, const std::string& label) {
  return {Eigen::Vector3f(x, 0, 1), label};
}

TEST(TemporalValidation, AcceptsALabelHeldInFourOfFiveFrames) {
  TemporalValidator v;
  const std::vector<std::string> labels = {"mug", "mug", "can", "mug", "mug", "mug"};
  std::vector<bool> accepted;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const auto d = v.update({at(0.01f * float(i), labels[i])});  // drifting 1 cm a frame
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].track, 0);
    accepted.push_back(d[0].accepted);
    if (d[0].accepted) {
      EXPECT_EQ(d[0].label, "mug");
    }
  }
  // Frames 0-3 hold at most 3 "mug"s; frame 4 has 4 of 5; frame 5 too (can, mug x4).
  EXPECT_EQ(accepted, (std::vector<bool>{false, false, false, false, true, true}));
}

TEST(TemporalValidation, AFlickeringLabelIsNeverAccepted) {
  TemporalValidator v;
  for (int i = 0; i < 10; ++i) {
    const auto d = v.update({at(0, i % 2 ? "mug" : "can")});
    EXPECT_FALSE(d[0].accepted);
    EXPECT_EQ(d[0].label, "unknown");
  }
}

TEST(TemporalValidation, UnknownAndMissedFramesDoNotVote) {
  TemporalValidator v;
  v.update({at(0, "box")});                                // frame 0
  v.update({at(0, "box")});                                // 1
  v.update({});                                            // 2: not seen, a miss
  v.update({at(0, "box")});                                // 3
  EXPECT_FALSE(v.update({at(0, "unknown")})[0].accepted);  // 4: frames 0-4 hold 3 boxes
  EXPECT_FALSE(v.update({at(0, "box")})[0].accepted);      // 5: 1-5, 3 boxes
  EXPECT_FALSE(v.update({at(0, "box")})[0].accepted);      // 6: 2-6, 3 boxes
  EXPECT_TRUE(v.update({at(0, "box")})[0].accepted);       // 7: 3-7, 4 boxes
}

TEST(TemporalValidation, TracksFollowTheNearestCentroidWithinTheGate) {
  TemporalValidator v;
  const auto first = v.update({at(0, "a"), at(0.5f, "b")});
  EXPECT_EQ(first[0].track, 0);
  EXPECT_EQ(first[1].track, 1);
  // Given in the other order, each still continues its own track.
  const auto second = v.update({at(0.52f, "b"), at(0.03f, "a")});
  EXPECT_EQ(second[0].track, 1);
  EXPECT_EQ(second[1].track, 0);
  // Farther than the gate (8 cm): a new track.
  EXPECT_EQ(v.update({at(0.3f, "c")})[0].track, 2);
}

}  // namespace
}  // namespace kinsim::recognition
