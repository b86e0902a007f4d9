// The pose vocabulary: the codec round-trips exactly, and every issue kind is worded once, naming
// the pose, the arm and the offending values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kecra/core/error.hpp"
#include "kecra/vocab/pose.hpp"

namespace kecra::vocab {
namespace {

TEST(PoseVocabularyTest, JsonCodecRoundTripsExactly) {
  Pose pose;
  pose.position = Vec3(0.4123456789, -0.1, 0.0712);
  pose.rpy = Vec3(0.0, 3.14159, -0.25);
  pose.arm = Arm::kLeft;
  pose.gripper_closed = true;
  const nlohmann::json j = pose;
  EXPECT_EQ(j.dump(), "[0.4123456789,-0.1,0.0712,0.0,3.14159,-0.25,1.0,1.0]");
  const Pose back = nlohmann::json::parse(j.dump()).get<Pose>();
  EXPECT_EQ(back.position, pose.position);
  EXPECT_EQ(back.rpy, pose.rpy);
  EXPECT_EQ(back.arm, Arm::kLeft);
  EXPECT_TRUE(back.gripper_closed);
  EXPECT_THROW(nlohmann::json::parse("[1, 2, 3]").get<Pose>(), InputError);
  EXPECT_THROW(nlohmann::json::parse("[0.4, 0, 0.1, 0, 3.14, 0, 2, 0]").get<Pose>(), InputError);
}

TEST(PoseVocabularyTest, EachIssueKindIsWordedWithItsValues) {
  const PoseIssue below{PoseIssueKind::kBelowTable, 3, Arm::kRight, 0, {-0.02, 0.035, 0.02}, ""};
  EXPECT_EQ(below.Text(),
            "pose 3 (right arm): z = -0.020000 m puts the TCP 3.5 cm below the lowest allowed height (table top + 2.0 cm)");
  const PoseIssue far{PoseIssueKind::kOutsideWorkspace, 0, Arm::kLeft, 0, {1.2, 0.0, 0.1, 1.19, 0.15, 0.945}, ""};
  EXPECT_EQ(far.Text(), "pose 0 (left arm): (1.200000, 0.000000, 0.100000) is outside the arm's workspace: 119.0 cm from "
                        "the shoulder, workspace 15.0 cm to 94.5 cm");
  const PoseIssue shape{PoseIssueKind::kWrongShape, 2, std::nullopt, 0, {}, "7 values"};
  EXPECT_EQ(shape.Text(), "pose 2 must have 8 numbers [x, y, z, roll, pitch, yaw, arm, gripper], got 7 values");
  const PoseIssue track{PoseIssueKind::kTrackingFailure, 4, Arm::kLeft, 0, {0.5}, "no convergence"};
  EXPECT_EQ(track.Text(), "pose 4: the left arm cannot follow the straight path at 50% of the segment: no convergence");
  // Every kind has a name, a sentence, and survives the codec.
  for (const auto& row : kPoseIssueKindNames) {
    PoseIssue issue{row.value, 1, Arm::kRight, 2, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, "why"};
    EXPECT_FALSE(issue.Text().empty()) << row.name;
    const PoseIssue back = nlohmann::json(issue).get<PoseIssue>();
    EXPECT_EQ(back.Text(), issue.Text()) << row.name;
  }
  EXPECT_THROW(nlohmann::json::parse(R"({"kind": "wobbly", "index": 0})").get<PoseIssue>(), InputError);
}

TEST(PoseVocabularyTest, ListsOverTheLimitAreOneIssue) {
  const auto list_of = [](std::size_t count) {
    std::string text = "[";
    for (std::size_t i = 0; i < count; ++i) text += std::string(i ? "," : "") + "[0.5, 0, 0.1, 0, 3.1416, 0, 0, 0]";
    return text + "]";
  };
  const PoseListParse parse = ParsePoseList(list_of(kMaxPosesPerList + 1));
  ASSERT_EQ(parse.issues.size(), 1u);
  EXPECT_EQ(parse.issues[0].kind, PoseIssueKind::kTooManyPoses);
  EXPECT_EQ(parse.issues[0].Text(), "the pose list holds 257 poses; at most 256 poses per list");
  EXPECT_TRUE(parse.poses.empty());
  EXPECT_TRUE(ParsePoseList(list_of(kMaxPosesPerList)).ok());  // exactly at the limit
}

TEST(PoseVocabularyTest, AnglesBeyondTwoPiAreRefused) {
  EXPECT_TRUE(ParsePoseList("[[0.5, 0, 0.1, -6.28, 3.1416, 6.28, 0, 0]]").ok());
  const PoseListParse wild = ParsePoseList("[[0.5, 0, 0.1, 0, 0, 0, 0, 0], [0.5, 0, 0.1, 0, 0, 1e308, 0, 0]]");
  ASSERT_EQ(wild.issues.size(), 1u);
  EXPECT_EQ(wild.issues[0].kind, PoseIssueKind::kAngleOutOfRange);
  EXPECT_EQ(wild.issues[0].Text(), "pose 1: yaw = 1e+308 rad is outside [-6.28319, 6.28319]; angles are in radians");
  EXPECT_EQ(ParsePoseList("[[0.5, 0, 0.1, 180, 0, 0, 0, 0]]").issues.at(0).Text(),
            "pose 0: roll = 180 rad is outside [-6.28319, 6.28319]; angles are in radians");
}

TEST(PoseVocabularyTest, ParsingNamesThePoseAndTheValue) {
  const PoseListParse parse = ParsePoseList(R"([[0.4, 0, 0.1, 0, 3.14, 0, 0, 0], [0.4, "x", 0.1, 0, 3.14, 0, 0, 0],
                                               [0.4, 0, 0.1, 0, 3.14, 0, 3, 0], [0.4, 0, 0.1, 0, 3.14, 0, 1, 0.5]])");
  ASSERT_EQ(parse.poses.size(), 1u);
  ASSERT_EQ(parse.issues.size(), 3u);
  EXPECT_EQ(parse.issues[0].kind, PoseIssueKind::kNotANumber);
  EXPECT_EQ(parse.issues[0].Text(), "pose 1 value 2 is not a number: \"x\"");
  EXPECT_EQ(parse.issues[1].Text(), "pose 2: arm must be 0 (right) or 1 (left), got 3");
  EXPECT_EQ(parse.issues[2].Text(), "pose 3: gripper must be 0 (open) or 1 (closed), got 0.5");
  EXPECT_EQ(ParsePoseList("{").issues.at(0).kind, PoseIssueKind::kNotJson);
  // A number too large for a double is an issue, not an exception (found by fuzz_pose_list).
  EXPECT_EQ(ParsePoseList("[[0.5, 0, -6e701170, 0, 3.14, 0, 0, 1]]").issues.at(0).kind, PoseIssueKind::kNotJson);
  EXPECT_EQ(ParsePoseList("{\"poses\": 3}").issues.at(0).Text(),
            "the pose list must be a JSON array of [x, y, z, roll, pitch, yaw, arm, gripper] arrays, got number");
}

}  // namespace
}  // namespace kecra::vocab
