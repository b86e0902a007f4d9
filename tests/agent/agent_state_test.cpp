// The agent's typed state survives its JSON codec whole (it is what every checkpoint holds), and a
// state the codec cannot read is refused with a message naming why.
#include <gtest/gtest.h>

#include "kecra/agent/state.hpp"
#include "kecra/core/error.hpp"

namespace kecra::agent {
namespace {

AgentState FilledState() {
  AgentState s;
  s.mode = AgentMode::kNoKg;
  s.instruction = "put the red cube beside the blue cube";
  s.environment = "Environment: ...";
  vocab::SubTask pick;
  pick.action = vocab::Action::kPick;
  pick.object = "red cube";
  pick.arm = vocab::Arm::kRight;
  vocab::SubTask place = pick;
  place.action = vocab::Action::kPlace;
  place.relation = vocab::Relation::kLeftOf;
  place.reference = "blue cube";
  s.tasks = {pick, place};
  vocab::Pose pose;
  pose.position = Vec3(0.45, 0.1, 0.12);
  pose.rpy = Vec3(0, 3.1416, 0.3);
  pose.gripper_closed = true;
  s.poses = {pose};
  s.task_feedback = {"use the left arm"};
  s.pose_feedback = {"the red cube dropped"};
  s.task_examples = {"example A"};
  s.pose_examples = {"example B"};
  s.task_reask = TaskReask{"not json", {"the answer contains no JSON object"}};
  s.pose_conversation = {{llm::Role::kSystem, "sys"}, {llm::Role::kAssistant, "[[...]]"}};
  s.pose_issues = {{vocab::PoseIssueKind::kBelowTable, 0, vocab::Arm::kRight, 0, {-0.01, 0.03, 0.02}, ""}};
  motion::ExecutionReport report;
  report.status = motion::ExecutionStatus::kCompleted;
  report.events = {{1.25, 3, "red cube slipped from the right gripper"}};
  report.dropped_objects = {0};
  report.sim_seconds = 5.5;
  report.steps = 2750;
  s.executions = {{{pose}, report}};
  s.steps = 6;
  s.fixes = 1;
  s.fixes_this_round = 1;
  s.task_reasks = 1;
  s.task_round = 1;
  s.pose_round = 1;
  s.status = EpisodeStatus::kApproved;
  s.detail = "approved by the operator";
  s.visits = {{"plan_tasks", 1, "2 tasks"}};
  s.llm_calls = {{"plan_tasks", {{llm::Role::kUser, "u"}}, "{...}", "stop", 120, 30, 0.5, false, 2,
                  {{1, llm::LlmErrorKind::kRateLimited, 429, "HTTP 429: slow down", 1.0}}, std::nullopt, ""},
                 {"generate_poses", {{llm::Role::kUser, "p"}}, "", "", 0, 0, 3.0, false, 4, {}, llm::LlmErrorKind::kServer,
                  "the LLM server failed (HTTP 503, 4 attempts)"}};
  s.llm_error = llm::LlmErrorKind::kServer;
  s.answers = {{"confirm_tasks", false, "use the left arm", false}};
  s.validation_errors = {"pose 0 (right arm): ..."};
  s.retrievals = {{RetrievalPoint::kConfirmPoses, "the red cube dropped", "past correction",
                   {{"episode/0123456789abcdef/pose_feedback/0", "it slipped", 0.81}}}};
  s.task_lists = {s.tasks, s.tasks};
  s.environments = {"- The red cube was not found.", s.environment};
  s.pose_fix_events = {{0, {"pose 1: below the lowest allowed height"}}};
  return s;
}

TEST(AgentStateTest, TheCodecKeepsEveryField) {
  const AgentState s = FilledState();
  const nlohmann::json j = s;
  const AgentState back = nlohmann::json::parse(j.dump()).get<AgentState>();
  EXPECT_EQ(nlohmann::json(back), j);  // nothing lost, nothing added
  EXPECT_EQ(back.tasks, s.tasks);
  EXPECT_EQ(back.executions.at(0).report.dropped_objects, std::vector<int>{0});
  EXPECT_EQ(back.executions.at(0).report.events.at(0).text, "red cube slipped from the right gripper");
  EXPECT_EQ(back.pose_issues.at(0).Text(), s.pose_issues.at(0).Text());
  EXPECT_EQ(back.status, EpisodeStatus::kApproved);
  EXPECT_EQ(back.retrievals.at(0).point, RetrievalPoint::kConfirmPoses);
  EXPECT_DOUBLE_EQ(back.retrievals.at(0).hits.at(0).similarity, 0.81);
  EXPECT_EQ(back.task_lists.size(), 2u);
  EXPECT_EQ(back.environments.at(0), "- The red cube was not found.");
  EXPECT_EQ(back.pose_fix_events.at(0).problems.at(0), "pose 1: below the lowest allowed height");
  const AgentState empty = nlohmann::json(AgentState{}).get<AgentState>();
  EXPECT_FALSE(empty.status);
  EXPECT_FALSE(empty.task_reask);
}

TEST(AgentStateTest, AnUnreadableStateIsRefusedWithTheReason) {
  nlohmann::json j = FilledState();
  j["state_version"] = 1;
  try {
    j.get<AgentState>();
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("layout version 1"), std::string::npos) << e.what();
  }
  j = FilledState();
  j.erase("executions");
  EXPECT_THROW(j.get<AgentState>(), Error);
  // Not an object at all, or a version that is not a number (found by fuzz_stored_records).
  EXPECT_THROW(nlohmann::json("a string").get<AgentState>(), Error);
  j = FilledState();
  j["state_version"] = "3";
  EXPECT_THROW(j.get<AgentState>(), Error);
  // A float where an integer is read, beyond the integer's range: an error, not undefined behaviour.
  j = FilledState();
  j["steps"] = 1.2e20;
  try {
    j.get<AgentState>();
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the number at '/steps' is out of range"), std::string::npos) << e.what();
  }
  j = FilledState();
  j["mode"] = "telepathy";
  try {
    j.get<AgentState>();
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("telepathy"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kecra::agent
