// The KECRA graph with a scripted chat model on the real scene, perception and executor.
#include "agent_fixture.hpp"

#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
#include <regex>

namespace kecra::agent {
namespace {

using testing::AgentTest;
using testing::ScriptedChatModel;
using testing::Text;

bool OnTop(const sim::SceneState& world, const sim::SceneModel& scene, const char* upper, const char* lower) {
  const Vec3 a = world.ObjectPose(*scene.FindObject(upper)).position, b = world.ObjectPose(*scene.FindObject(lower)).position;
  return (a - b).head<2>().norm() < 0.015 && std::abs(a.z() - b.z() - 0.05) < 0.005;
}

TEST_F(AgentTest, ApproveApproveStacksRedOnBlueInFourSteps) {
  ScriptedChatModel chat({Text(testing::kRedOnBlueTasks), RedOnBluePoses()});
  auto agent = MakeAgent(chat);
  ScriptedAnswers op({OperatorAnswer::Approve(), OperatorAnswer::Approve()});
  const EpisodeResult result = agent->RunEpisode("t1", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kSuccess) << result.detail;
  EXPECT_EQ(result.steps, 4);
  EXPECT_EQ(result.fixes, 0);
  EXPECT_EQ(result.llm_calls, 2);
  EXPECT_TRUE(OnTop(*world_, *loaded_.model, "red_cube", "blue_cube"));
  // The first prompt carries the perceived environment and the instruction.
  EXPECT_NE(chat.UserPrompt(0).find("Environment (perception: rendered RGB-D):"), std::string::npos);
  EXPECT_NE(chat.UserPrompt(0).find("- The red cube is"), std::string::npos);
  EXPECT_NE(chat.UserPrompt(0).find("put the red cube on the blue cube"), std::string::npos);
  EXPECT_EQ(result.record["operator_answers"].size(), 2u);
  EXPECT_EQ(result.record["executions"].size(), 1u);
}

TEST_F(AgentTest, OneTaskCorrectionCostsTwoStepsAndReachesThePlanner) {
  const std::string correction = "use the right arm and put it exactly on top of the blue cube";
  const std::string approval = "approve, looks good";  // a person's approval with a remark
  ScriptedChatModel chat({Text(R"({"tasks": [{"action": "pick", "object": "red cube", "arm": "left"}]})"),
                          Text(testing::kRedOnBlueTasks), RedOnBluePoses()});
  auto agent = MakeAgent(chat);
  ScriptedAnswers op({OperatorAnswer::Correct(correction), OperatorAnswer{true, approval, std::nullopt}, OperatorAnswer::Approve()});
  const EpisodeResult result = agent->RunEpisode("t2", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kSuccess) << result.detail;
  EXPECT_EQ(result.steps, 6);
  ASSERT_EQ(chat.requests.size(), 3u);
  EXPECT_EQ(chat.UserPrompt(0).find(correction), std::string::npos);
  EXPECT_NE(chat.UserPrompt(1).find(correction), std::string::npos);
  for (const auto& request : chat.requests) {
    for (const auto& message : request.messages) EXPECT_EQ(message.content.find(approval), std::string::npos);
  }
}

TEST_F(AgentTest, MalformedPosesGoThroughPoseFixOnce) {
  ScriptedChatModel chat({Text(testing::kRedOnBlueTasks), Text("{\"poses\": [[0.5, 0.02, 0.1, 0, 3.14, 0, 0]]}"),
                          RedOnBluePoses()});
  auto agent = MakeAgent(chat);
  ScriptedAnswers op({OperatorAnswer::Approve(), OperatorAnswer::Approve()});
  const EpisodeResult result = agent->RunEpisode("t3", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kSuccess) << result.detail;
  EXPECT_EQ(result.fixes, 1);
  EXPECT_EQ(result.steps, 4);
  // The fix prompt shows the model its answer and the specific error.
  const std::string fix_prompt = chat.UserPrompt(2);
  EXPECT_NE(fix_prompt.find("[[0.5, 0.02, 0.1, 0, 3.14, 0, 0]]"), std::string::npos) << fix_prompt;
  EXPECT_NE(fix_prompt.find("pose 0 must have 8 numbers"), std::string::npos) << fix_prompt;
}

TEST_F(AgentTest, AlwaysMalformedEndsAsInvalidOutputAfterTheCap) {
  std::deque<testing::Answer> answers{Text(testing::kRedOnBlueTasks)};
  for (int i = 0; i < 10; ++i) answers.push_back(Text("I cannot do that."));
  ScriptedChatModel chat(answers);
  auto agent = MakeAgent(chat);
  ScriptedAnswers op({OperatorAnswer::Approve()});
  const EpisodeResult result = agent->RunEpisode("t4", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kInvalidOutput) << result.detail;
  EXPECT_EQ(result.fixes, agent->config().max_pose_fixes);
  EXPECT_EQ(chat.requests.size(), 2u + agent->config().max_pose_fixes);
  EXPECT_EQ(result.steps, 3);  // Plan, Confirm Tasks, Generate Poses; never Confirm Poses
}

// The red cube's centre in the right arm's frame, as a description line states it.
std::optional<Vec3> DescribedRedInRightFrame(const std::string& prompt) {
  const std::regex line(R"(- The red cube is [^\n]*?\(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\) m in the right arm's base frame)");
  std::smatch match;
  if (!std::regex_search(prompt, match, line)) return std::nullopt;
  return Vec3(std::stod(match[1]), std::stod(match[2]), std::stod(match[3]));
}

TEST_F(AgentTest, SlipIsReportedAndTheRetryPlansFromTheNewPosition) {
  motion::SlipEvent slip;
  slip.object = *loaded_.model->FindObject("red_cube");
  slip.during_pose = 3;  // while carrying it toward the blue cube
  ScriptedChatModel chat({Text(testing::kRedOnBlueTasks), RedOnBluePoses(), RedOnBluePoses()});
  auto agent = MakeAgent(chat, AgentMode::kKecra, {slip});
  ScriptedAnswers op({OperatorAnswer::Approve(), OperatorAnswer::Correct("the red cube dropped, pick it up again"),
                      OperatorAnswer::Approve()});
  const EpisodeResult result = agent->RunEpisode("t5", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kSuccess) << result.detail;
  EXPECT_EQ(result.steps, 6);
  ASSERT_EQ(result.record["executions"].size(), 2u);
  EXPECT_NE(result.record["executions"][0].dump().find("slipped"), std::string::npos);
  ASSERT_EQ(chat.requests.size(), 3u);
  const std::string retry = chat.UserPrompt(2);
  EXPECT_NE(retry.find("the red cube dropped"), std::string::npos);
  const auto before = DescribedRedInRightFrame(chat.UserPrompt(1));
  const auto after = DescribedRedInRightFrame(retry);
  ASSERT_TRUE(before && after) << retry;
  EXPECT_GT((*after - *before).norm(), 0.002);  // it fell somewhere else, and perception saw it
}

TEST_F(AgentTest, RewindToConfirmTasksRestoresTheWorldAndBranches) {
  ScriptedChatModel chat({Text(testing::kRedOnBlueTasks), RedOnBluePoses(), Text(testing::kRedOnBlueTasks), RedOnBluePoses()});
  auto agent = MakeAgent(chat);
  ScriptedAnswers first({OperatorAnswer::Approve(), OperatorAnswer::Approve()});
  ASSERT_EQ(agent->RunEpisode("t6", "put the red cube on the blue cube", first).status, EpisodeStatus::kSuccess);
  ASSERT_TRUE(OnTop(*world_, *loaded_.model, "red_cube", "blue_cube"));
  std::int64_t confirm_tasks = 0;
  for (const auto& info : checkpoints_->History("t6")) {
    if (info.node == "confirm_tasks" && info.status == graph::CheckpointStatus::kInterrupted) confirm_tasks = info.checkpoint_id;
  }
  ASSERT_GT(confirm_tasks, 0);
  const auto history_before = checkpoints_->History("t6").size();
  ScriptedAnswers second({OperatorAnswer::Correct("use the right arm, and place it gently"), OperatorAnswer::Approve(),
                          OperatorAnswer::Approve()});
  const EpisodeResult rewound = agent->RewindTo(confirm_tasks, second);
  EXPECT_EQ(rewound.status, EpisodeStatus::kSuccess) << rewound.detail;
  const auto history = checkpoints_->History("t6");
  EXPECT_GT(history.size(), history_before);
  // The rewound checkpoint has two children (the original branch and the new one); the new
  // branch's first checkpoint holds the world exactly as saved at Confirm Tasks.
  std::vector<std::int64_t> children;
  for (const auto& info : history) {
    if (info.parent_id == confirm_tasks) children.push_back(info.checkpoint_id);
  }
  ASSERT_EQ(children.size(), 2u);
  const graph::Checkpoint saved = checkpoints_->Get(confirm_tasks);
  const graph::Checkpoint rewound_child = checkpoints_->Get(children.back());
  ASSERT_TRUE(saved.world_snapshot && rewound_child.world_snapshot);
  sim::SceneState a(*loaded_.model), b(*loaded_.model);
  a.RestoreSnapshot(*saved.world_snapshot);
  b.RestoreSnapshot(*rewound_child.world_snapshot);
  for (std::size_t i = 0; i < loaded_.model->objects().size(); ++i) {
    EXPECT_LT((a.ObjectPose(static_cast<int>(i)).position - b.ObjectPose(static_cast<int>(i)).position).norm(), 1e-9);
  }
  EXPECT_NE(chat.UserPrompt(2).find("place it gently"), std::string::npos);
}

TEST_F(AgentTest, PromptOnlyIsOneCallAndOneStep) {
  ScriptedChatModel chat({RedOnBluePoses()});
  auto agent = MakeAgent(chat, AgentMode::kPromptOnly);
  ScriptedAnswers op({});
  const EpisodeResult result = agent->RunEpisode("t7", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kSuccess) << result.detail;
  EXPECT_EQ(chat.requests.size(), 1u);
  EXPECT_EQ(result.steps, 1);
  EXPECT_EQ(op.used(), 0u);
}

TEST_F(AgentTest, EmptyInstructionAndUnknownCheckpointAreClearErrors) {
  ScriptedChatModel chat({});
  auto agent = MakeAgent(chat);
  ScriptedAnswers op({});
  try {
    agent->RunEpisode("t8", "   ", op);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("instruction is empty"), std::string::npos);
  }
  try {
    agent->RunEpisode("t8", "put the yellow ball into the box", op);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("names no object in view (in view: red cube, blue cube"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(chat.requests.empty());
  EXPECT_FALSE(checkpoints_->HasThread("t8"));  // nothing was stored
  try {
    agent->RewindTo(987654, op);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("987654"), std::string::npos);
  }
}

TEST_F(AgentTest, EmptyOperatorAnswerIsAskedAgainAndCostsNoStep) {
  ScriptedChatModel chat({Text(testing::kRedOnBlueTasks), RedOnBluePoses()});
  auto agent = MakeAgent(chat);
  ScriptedAnswers op({OperatorAnswer::Correct(""), OperatorAnswer::Approve(), OperatorAnswer::Approve()});
  const EpisodeResult result = agent->RunEpisode("t9", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kSuccess) << result.detail;
  EXPECT_EQ(result.steps, 4);
  EXPECT_EQ(op.used(), 3u);
}

TEST_F(AgentTest, LlmFailureEndsTheEpisodeWithTheLlmErrorStatus) {
  ScriptedChatModel chat({});
  auto agent = MakeAgent(chat);
  ScriptedAnswers op({});
  const EpisodeResult result = agent->RunEpisode("t10", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kLlmError);
  EXPECT_NE(result.detail.find("no more answers"), std::string::npos);
}

}  // namespace
}  // namespace kecra::agent

namespace kecra::agent {
namespace {

using testing::AgentTest;
using testing::ScriptedChatModel;

bool OnTopAfterResume(const sim::SceneState& world, const sim::SceneModel& scene) {
  const Vec3 a = world.ObjectPose(*scene.FindObject("red_cube")).position, b = world.ObjectPose(*scene.FindObject("blue_cube")).position;
  return (a - b).head<2>().norm() < 0.015 && std::abs(a.z() - b.z() - 0.05) < 0.005;
}

TEST_F(AgentTest, CheckpointsSurviveAKilledProcessAndTheThreadResumes) {
  checkpoints_.reset();  // the probe writes the file; this process only reads it afterwards
  const std::string command = "exec " + std::string(KECRA_AGENT_CRASH_PROBE) + " " + db_path_.string();
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
  checkpoints_ = std::make_unique<graph::Checkpointer>(db_path_);
  const auto history = checkpoints_->History("crash");
  ASSERT_FALSE(history.empty());
  EXPECT_EQ(history.back().node, "confirm_poses");
  EXPECT_EQ(history.back().status, graph::CheckpointStatus::kInterrupted);
  // A fresh agent (new process state, fresh world) resumes the thread from its last checkpoint.
  ScriptedChatModel chat({});
  auto agent = MakeAgent(chat);
  world_->ResetToReady();
  ScriptedAnswers op({OperatorAnswer::Approve()});
  const EpisodeResult result = agent->ResumeThread("crash", op);
  EXPECT_EQ(result.status, EpisodeStatus::kSuccess) << result.detail;
  EXPECT_EQ(result.steps, 4);
  EXPECT_TRUE(OnTopAfterResume(*world_, *loaded_.model));  // the world came back from the snapshot
}

}  // namespace
}  // namespace kecra::agent

#include <sstream>

#include "kecra/agent/terminal_operator.hpp"

namespace kecra::agent {
namespace {

TEST_F(AgentTest, TerminalOperatorCorrectsRewindsAndApproves) {
  ScriptedChatModel chat({testing::Text(testing::kRedOnBlueTasks), testing::Text(testing::kRedOnBlueTasks),
                          testing::Text(testing::kRedOnBlueTasks), RedOnBluePoses(), testing::Text(testing::kRedOnBlueTasks)});
  auto agent = MakeAgent(chat);
  // Correct once, look at the history, go back to the first Confirm Tasks (checkpoint 3: start,
  // after Plan Tasks, the interrupt), answer it differently, then approve twice.
  std::istringstream in("\nplease use the right arm\nhistory\nrewind 999\nrewind 3\nuse the right arm, gently\napprove\nyes\n");
  std::ostringstream out;
  TerminalOperator op(in, out, checkpoints_.get());
  const EpisodeResult result = agent->RunEpisode("term", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kSuccess) << result.detail << out.str();
  EXPECT_NE(out.str().find("Proposed sub-tasks:"), std::string::npos);
  EXPECT_NE(out.str().find("checkpoint 3 (parent 2): confirm_tasks, interrupted"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("note: checkpoint 999 does not exist"), std::string::npos) << out.str();
  EXPECT_NE(chat.UserPrompt(2).find("use the right arm, gently"), std::string::npos);
  EXPECT_EQ(chat.UserPrompt(2).find("please use the right arm\""), std::string::npos);  // the other branch's words
  std::istringstream ended("");
  TerminalOperator quitter(ended, out, nullptr);
  EXPECT_THROW(agent->RunEpisode("term2", "put the red cube on the blue cube", quitter), OperatorQuit);
}

}  // namespace
}  // namespace kecra::agent
