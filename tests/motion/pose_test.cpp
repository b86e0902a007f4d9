#include "kecra/motion/pose.hpp"

#include <gtest/gtest.h>

#include "kecra/motion/executor.hpp"
#include "plan_helpers.hpp"

namespace kecra::motion {
namespace {

bool HasIssue(const std::vector<PoseIssue>& issues, int index, const std::string& text) {
  for (const auto& issue : issues) {
    if (issue.index == index && issue.Text().find(text) != std::string::npos) return true;
  }
  return false;
}

std::string Dump(const std::vector<PoseIssue>& issues) {
  std::string out;
  for (const auto& issue : issues) out += issue.Text() + "\n";
  return out;
}

TEST(PoseParseTest, ReadsThePapersFormat) {
  const auto parse = ParsePoseList("[[0.5, 0.025, 0.06, 0, 3.1416, 0, 0, 1], [0,0,0,0,0,0,1,0]]");
  ASSERT_TRUE(parse.ok()) << Dump(parse.issues);
  ASSERT_EQ(parse.poses.size(), 2u);
  EXPECT_EQ(parse.poses[0].arm, sim::ArmSide::kRight);
  EXPECT_TRUE(parse.poses[0].gripper_closed);
  EXPECT_TRUE(parse.poses[1].IsReady());
  EXPECT_EQ(parse.poses[1].arm, sim::ArmSide::kLeft);
  EXPECT_EQ(ParsePoseList(FormatPoseList(parse.poses)).poses.size(), 2u);
}

TEST(PoseParseTest, NamesEachMalformedPoseByIndex) {
  const auto parse = ParsePoseList(R"({"poses": [[0.5, 0, 0.1, 0, 3.14, 0, 0, 1],
      [0.5, 0, 0.1, 0, 3.14, 0, 0], [0.5, 0, "high", 0, 3.14, 0, 0, 1], [0.5, 0, 0.1, 0, 3.14, 0, 2, 1],
      [0.5, 0, 0.1, 0, 3.14, 0, 0, 0.5]]})");
  EXPECT_TRUE(HasIssue(parse.issues, 1, "8 numbers")) << Dump(parse.issues);
  EXPECT_TRUE(HasIssue(parse.issues, 2, "not a number")) << Dump(parse.issues);
  EXPECT_TRUE(HasIssue(parse.issues, 3, "arm must be 0 (right) or 1 (left), got 2")) << Dump(parse.issues);
  EXPECT_TRUE(HasIssue(parse.issues, 4, "gripper must be 0 (open) or 1 (closed)")) << Dump(parse.issues);
  EXPECT_FALSE(ParsePoseList("[[1,2,3").ok());
  EXPECT_TRUE(HasIssue(ParsePoseList("{\"x\": 1}").issues, -1, "JSON array"));
}

class PoseValidationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = sim::SceneModel::LoadDefault();
    state_ = std::make_unique<sim::SceneState>(*scene_);
  }
  std::unique_ptr<sim::SceneModel> scene_;
  std::unique_ptr<sim::SceneState> state_;
};

TEST_F(PoseValidationTest, RejectsBadPosesBeforeAnythingMoves) {
  Executor executor(*scene_);
  const Vec3 red = state_->ObjectPose(*scene_->FindObject("red_cube")).position;
  std::vector<Pose> poses;
  testing::AppendPick(poses, *scene_, sim::ArmSide::kRight, red);
  Pose far = poses[0];
  far.position = Vec3(1.3, 0.2, 0.3);  // beyond the reach
  Pose low = poses[0];
  low.position.z() = -0.05;  // below the table top
  Pose nan = poses[0];
  nan.position.x() = std::nan("");
  poses.insert(poses.begin() + 1, far);
  poses.push_back(low);
  poses.push_back(nan);
  const auto before = state_->mj()->qpos[scene_->arm(sim::ArmSide::kRight).qpos_adr[0]];
  const ExecutionReport report = executor.Execute(*state_, poses);
  EXPECT_EQ(report.status, ExecutionStatus::kRejected);
  EXPECT_TRUE(HasIssue(report.issues, 1, "outside the arm's workspace")) << report.Summary();
  EXPECT_TRUE(HasIssue(report.issues, 4, "below the lowest allowed height")) << report.Summary();
  EXPECT_TRUE(HasIssue(report.issues, 5, "finite")) << report.Summary();
  EXPECT_EQ(report.issues.size(), 3u) << report.Summary();
  EXPECT_EQ(state_->time(), 0.0);
  EXPECT_EQ(state_->mj()->qpos[scene_->arm(sim::ArmSide::kRight).qpos_adr[0]], before);
}

TEST_F(PoseValidationTest, CrossArmTargetsAreOutOfReach) {
  Executor executor(*scene_);
  // The right arm cannot reach the left arm's cubes (the paper's scene is built that way).
  const Vec3 purple = state_->ObjectPose(*scene_->FindObject("purple_cube")).position;
  std::vector<Pose> poses;
  testing::AppendPick(poses, *scene_, sim::ArmSide::kRight, purple);
  const auto issues = executor.Validate(*state_, poses);
  EXPECT_TRUE(HasIssue(issues, 0, "outside the arm's workspace")) << Dump(issues);
}

}  // namespace
}  // namespace kecra::motion
