// The KECRA graph with a scripted chat model on the real scene, perception and executor.
#include "agent_fixture.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>

#include "kecra/operators/scripted_operator.hpp"
#include "kecra/vocab/answer.hpp"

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
  operators::ScriptedAnswers op({dialogue::OperatorAnswer::Approve(), dialogue::OperatorAnswer::Approve()});
  const EpisodeResult result = agent->RunEpisode("t1", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kApproved) << result.detail;
  EXPECT_EQ(result.steps, 4);
  EXPECT_EQ(result.fixes, 0);
  EXPECT_EQ(result.llm_calls, 2);
  EXPECT_TRUE(OnTop(*world_, *loaded_.model, "red_cube", "blue_cube"));
  // The first prompt carries the perceived environment and the instruction.
  EXPECT_NE(chat.UserPrompt(0).find("Environment (perception: rendered RGB-D):"), std::string::npos);
  EXPECT_NE(chat.UserPrompt(0).find("- The red cube is"), std::string::npos);
  EXPECT_NE(chat.UserPrompt(0).find("put the red cube on the blue cube"), std::string::npos);
  EXPECT_EQ(result.state.answers.size(), 2u);
  EXPECT_EQ(result.state.executions.size(), 1u);
  EXPECT_EQ(result.state.visits.size(), 5u);  // plan, confirm, generate, execute, confirm
}

TEST_F(AgentTest, OneTaskCorrectionCostsTwoStepsAndReachesThePlanner) {
  const std::string correction = "use the right arm and put it exactly on top of the blue cube";
  const std::string approval = "approve, looks good";  // a person's approval with a remark
  ScriptedChatModel chat({Text(R"({"tasks": [{"action": "pick", "object": "red cube", "arm": "left"}]})"),
                          Text(testing::kRedOnBlueTasks), RedOnBluePoses()});
  auto agent = MakeAgent(chat);
  operators::ScriptedAnswers op({dialogue::OperatorAnswer::Correct(correction), dialogue::OperatorAnswer{true, approval, std::nullopt}, dialogue::OperatorAnswer::Approve()});
  const EpisodeResult result = agent->RunEpisode("t2", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kApproved) << result.detail;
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
  operators::ScriptedAnswers op({dialogue::OperatorAnswer::Approve(), dialogue::OperatorAnswer::Approve()});
  const EpisodeResult result = agent->RunEpisode("t3", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kApproved) << result.detail;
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
  operators::ScriptedAnswers op({dialogue::OperatorAnswer::Approve()});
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
  ScriptedChatModel chat({Text(testing::kRedOnBlueTasks), RedOnBluePoses(), RedOnBluePoses()});
  auto agent = MakeAgent(chat, AgentMode::kKecra, {testing::RedSlipsWhileCarried(*loaded_.model)});
  operators::ScriptedAnswers op({dialogue::OperatorAnswer::Approve(), dialogue::OperatorAnswer::Correct("the red cube dropped, pick it up again"),
                      dialogue::OperatorAnswer::Approve()});
  const EpisodeResult result = agent->RunEpisode("t5", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kApproved) << result.detail;
  EXPECT_EQ(result.steps, 6);
  ASSERT_EQ(result.state.executions.size(), 2u);
  EXPECT_NE(result.state.executions[0].report.Summary().find("slipped"), std::string::npos);
  EXPECT_EQ(result.state.executions[0].report.dropped_objects, std::vector<int>{*loaded_.model->FindObject("red_cube")});
  EXPECT_TRUE(OnTop(*world_, *loaded_.model, "red_cube", "blue_cube"));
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
  operators::ScriptedAnswers first({dialogue::OperatorAnswer::Approve(), dialogue::OperatorAnswer::Approve()});
  ASSERT_EQ(agent->RunEpisode("t6", "put the red cube on the blue cube", first).status, EpisodeStatus::kApproved);
  ASSERT_TRUE(OnTop(*world_, *loaded_.model, "red_cube", "blue_cube"));
  std::int64_t confirm_tasks = 0;
  for (const auto& info : checkpoints_->History("t6")) {
    if (info.node == "confirm_tasks" && info.status == graph::CheckpointStatus::kInterrupted) confirm_tasks = info.checkpoint_id;
  }
  ASSERT_GT(confirm_tasks, 0);
  const auto history_before = checkpoints_->History("t6").size();
  operators::ScriptedAnswers second({dialogue::OperatorAnswer::Correct("use the right arm, and place it gently"), dialogue::OperatorAnswer::Approve(),
                          dialogue::OperatorAnswer::Approve()});
  const EpisodeResult rewound = agent->RewindTo(confirm_tasks, second);
  EXPECT_EQ(rewound.status, EpisodeStatus::kApproved) << rewound.detail;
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
  operators::ScriptedAnswers op({});
  const EpisodeResult result = agent->RunEpisode("t7", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kExecuted) << result.detail;
  EXPECT_TRUE(OnTop(*world_, *loaded_.model, "red_cube", "blue_cube"));
  EXPECT_EQ(chat.requests.size(), 1u);
  EXPECT_EQ(result.steps, 1);
  EXPECT_EQ(op.used(), 0u);
  // With no demonstrations given, the prompt never mentions any.
  for (const auto& message : chat.requests.at(0).messages) {
    std::string lower = message.content;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    EXPECT_EQ(lower.find("demonstration"), std::string::npos) << message.content;
  }
}

TEST_F(AgentTest, EmptyInstructionAndUnknownCheckpointAreClearErrors) {
  ScriptedChatModel chat({});
  auto agent = MakeAgent(chat);
  operators::ScriptedAnswers op({});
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

TEST_F(AgentTest, AnInstructionNamingObjectsBySynonymsIsAccepted) {
  ScriptedChatModel chat({Text(testing::kRedOnBlueTasks)});
  auto agent = MakeAgent(chat);
  // Colour words perception accepts for the cubes on the table ("scarlet" red, "navy" blue).
  const graph::RunOutcome outcome = agent->Start("syn", "stack the scarlet cube upon the navy cube");
  EXPECT_EQ(outcome.status, graph::RunStatus::kInterrupted);
  ASSERT_EQ(chat.requests.size(), 1u);
  EXPECT_NE(chat.UserPrompt(0).find("stack the scarlet cube upon the navy cube"), std::string::npos);
  EXPECT_THROW(agent->Start("syn2", "put the orange ball in the box"), InputError);
}

TEST_F(AgentTest, EmptyOperatorAnswerIsAskedAgainAndCostsNoStep) {
  ScriptedChatModel chat({Text(testing::kRedOnBlueTasks), RedOnBluePoses()});
  auto agent = MakeAgent(chat);
  operators::ScriptedAnswers op({dialogue::OperatorAnswer::Correct(""), dialogue::OperatorAnswer::Approve(), dialogue::OperatorAnswer::Approve()});
  const EpisodeResult result = agent->RunEpisode("t9", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kApproved) << result.detail;
  EXPECT_EQ(result.steps, 4);
  EXPECT_EQ(op.used(), 3u);
}

TEST_F(AgentTest, LlmFailureEndsTheEpisodeWithTheLlmErrorStatus) {
  ScriptedChatModel chat({});
  auto agent = MakeAgent(chat);
  operators::ScriptedAnswers op({});
  const EpisodeResult result = agent->RunEpisode("t10", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kLlmError);
  EXPECT_NE(result.detail.find("no more answers"), std::string::npos);
  // The failed call is in the record, with the error's kind, which the state keeps too.
  ASSERT_EQ(result.state.llm_calls.size(), 1u);
  EXPECT_EQ(result.state.llm_calls[0].error, llm::LlmErrorKind::kEmptyAnswer);
  EXPECT_NE(result.state.llm_calls[0].error_message.find("no more answers"), std::string::npos);
  EXPECT_EQ(result.state.llm_error, llm::LlmErrorKind::kEmptyAnswer);
  const AgentState back = nlohmann::json(result.state).get<AgentState>();
  EXPECT_EQ(back.llm_error, llm::LlmErrorKind::kEmptyAnswer);
  EXPECT_EQ(back.llm_calls.at(0).error, llm::LlmErrorKind::kEmptyAnswer);
}

TEST_F(AgentTest, AnswersOverTheBoundAreInvalidOutputAndKeptCut) {
  std::string huge = testing::kRedOnBlueTasks;
  huge += std::string(200000, ' ');  // a valid plan followed by 200 KB of nothing
  std::deque<testing::Answer> answers;
  for (int i = 0; i < 10; ++i) answers.push_back(Text(huge));
  ScriptedChatModel chat(answers);
  auto agent = MakeAgent(chat);
  operators::ScriptedAnswers op({});
  const EpisodeResult result = agent->RunEpisode("t11", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kInvalidOutput) << result.detail;
  EXPECT_NE(result.detail.find("longer than 65536 bytes"), std::string::npos) << result.detail;
  // What is kept and shown again is bounded: the record's answers and the re-ask prompt.
  for (const LlmCall& call : result.state.llm_calls) {
    EXPECT_LT(call.answer.size(), vocab::kMaxAnswerBytes + 200);
    EXPECT_NE(call.answer.find("the answer was 2"), std::string::npos);
  }
  for (const auto& request : chat.requests) {
    std::size_t bytes = 0;
    for (const auto& message : request.messages) bytes += message.content.size();
    EXPECT_LT(bytes, 3 * vocab::kMaxAnswerBytes);
  }
}

}  // namespace
}  // namespace kecra::agent

namespace kecra::agent {
namespace {

using testing::AgentTest;
using testing::ScriptedChatModel;

// Forwards to the scripted operator and keeps what it was shown and what it said at Confirm Poses.
class ReviewRecorder final : public dialogue::Operator {
 public:
  explicit ReviewRecorder(dialogue::Operator& inner) : inner_(inner) {}
  dialogue::OperatorAnswer ReviewTasks(const dialogue::TaskReview& review) override { return inner_.ReviewTasks(review); }
  dialogue::OperatorAnswer ReviewPoses(const dialogue::PoseReview& review) override {
    texts.push_back(dialogue::FormatPoseReview(review));
    dropped.push_back(review.execution.dropped_objects);
    const dialogue::OperatorAnswer answer = inner_.ReviewPoses(review);
    answers.push_back(answer.approved ? "" : answer.correction);
    return answer;
  }
  std::string Describe() const override { return inner_.Describe(); }
  std::vector<std::string> texts;
  std::vector<std::vector<int>> dropped;
  std::vector<std::string> answers;  // empty: approved

 private:
  dialogue::Operator& inner_;
};

// The first Confirm Poses review, the dropped objects, the operator's answer and the next prompt are
// the reference run's.
void ExpectSameFirstReview(const ReviewRecorder& seen, const ScriptedChatModel& chat, const ReviewRecorder& reference,
                           const std::string& reference_prompt) {
  ASSERT_FALSE(seen.texts.empty());
  EXPECT_EQ(seen.texts[0], reference.texts[0]);
  EXPECT_EQ(seen.dropped[0], reference.dropped[0]);
  EXPECT_EQ(seen.answers[0], reference.answers[0]);
  ASSERT_FALSE(chat.requests.empty());
  EXPECT_EQ(chat.UserPrompt(0), reference_prompt);
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The scripted operator reads the Confirm Poses review (the dropped cube, the table): the review a
// killed-and-resumed thread shows, and the one a rewind to that checkpoint shows, must be the
// uninterrupted run's, and so must the operator's answer and the next prompt.
TEST_F(AgentTest, TheConfirmPosesReviewIsTheSameAfterAKillAndAfterARewind) {
  const std::vector<motion::SlipEvent> slip = {testing::RedSlipsWhileCarried(*loaded_.model)};
  const int red = *loaded_.model->FindObject("red_cube");
  // 1. Uninterrupted.
  ScriptedChatModel chat({Text(testing::kRedOnBlueTasks), RedOnBluePoses(), RedOnBluePoses()});
  auto agent = MakeAgent(chat, AgentMode::kKecra, slip);
  operators::ScriptedOperator scripted(*loaded_.model, loaded_.scenario, testing::kReviewOperatorSeed);
  ReviewRecorder uninterrupted(scripted);
  const EpisodeResult result = agent->RunEpisode("crash", "put the red cube on the blue cube", uninterrupted);
  ASSERT_EQ(result.status, EpisodeStatus::kApproved) << result.detail;
  ASSERT_GE(uninterrupted.texts.size(), 2u);
  EXPECT_EQ(uninterrupted.dropped[0], std::vector<int>{red});
  EXPECT_NE(uninterrupted.texts[0].find("Dropped: red cube"), std::string::npos) << uninterrupted.texts[0];
  EXPECT_NE(uninterrupted.answers[0].find("red cube"), std::string::npos) << uninterrupted.answers[0];
  EXPECT_EQ(scripted.last_pose_problems().size(), 0u);  // the retry was approved
  ASSERT_EQ(chat.requests.size(), 3u);
  const std::string next_prompt = chat.UserPrompt(2);
  EXPECT_NE(next_prompt.find(uninterrupted.answers[0]), std::string::npos);

  // 2. Killed at Confirm Poses (another process, another database), then resumed by a fresh agent
  // over a world reset to the ready pose: the world and the report come back from the checkpoint.
  const std::filesystem::path crash_db = db_path_.string() + ".crash.db";
  const std::filesystem::path seen_file = db_path_.string() + ".review.txt";
  std::filesystem::remove(crash_db);
  const std::string command = "exec " + std::string(KECRA_AGENT_CRASH_PROBE) + " " + crash_db.string() + " " + seen_file.string();
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
  EXPECT_EQ(ReadFile(seen_file), uninterrupted.texts[0]);
  {
    graph::Checkpointer store(crash_db);
    const auto history = store.History("crash");
    ASSERT_FALSE(history.empty());
    EXPECT_EQ(history.back().node, "confirm_poses");
    EXPECT_EQ(history.back().status, graph::CheckpointStatus::kInterrupted);
    world_->ResetToReady();
    ScriptedChatModel resumed_chat({RedOnBluePoses()});
    auto resumed_agent = MakeAgent(resumed_chat, AgentMode::kKecra, slip, &store);
    operators::ScriptedOperator resumed_op(*loaded_.model, loaded_.scenario, testing::kReviewOperatorSeed);
    ReviewRecorder resumed(resumed_op);
    const EpisodeResult finished = resumed_agent->ResumeThread("crash", resumed);
    EXPECT_EQ(finished.status, EpisodeStatus::kApproved) << finished.detail;
    ExpectSameFirstReview(resumed, resumed_chat, uninterrupted, next_prompt);
    EXPECT_EQ(finished.steps, result.steps);
  }
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(crash_db.string() + suffix);
  std::filesystem::remove(seen_file);

  // 3. Rewind the finished thread to its first Confirm Poses checkpoint.
  std::int64_t confirm_poses = 0;
  for (const auto& info : checkpoints_->History("crash")) {
    if (confirm_poses == 0 && info.node == "confirm_poses" && info.status == graph::CheckpointStatus::kInterrupted) {
      confirm_poses = info.checkpoint_id;
    }
  }
  ASSERT_GT(confirm_poses, 0);
  world_->ResetToReady();
  ScriptedChatModel rewind_chat({RedOnBluePoses()});
  auto rewind_agent = MakeAgent(rewind_chat, AgentMode::kKecra, slip);
  operators::ScriptedOperator rewind_op(*loaded_.model, loaded_.scenario, testing::kReviewOperatorSeed);
  ReviewRecorder rewound(rewind_op);
  EXPECT_EQ(rewind_agent->RewindTo(confirm_poses, rewound).status, EpisodeStatus::kApproved);
  ExpectSameFirstReview(rewound, rewind_chat, uninterrupted, next_prompt);
}

}  // namespace
}  // namespace kecra::agent

#include <sstream>

#include "kecra/operators/terminal_operator.hpp"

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
  operators::TerminalOperator op(in, out, checkpoints_.get());
  const EpisodeResult result = agent->RunEpisode("term", "put the red cube on the blue cube", op);
  EXPECT_EQ(result.status, EpisodeStatus::kApproved) << result.detail << out.str();
  EXPECT_NE(out.str().find("Proposed sub-tasks:"), std::string::npos);
  EXPECT_NE(out.str().find("checkpoint 3 (parent 2): confirm_tasks, interrupted"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("note: checkpoint 999 does not exist"), std::string::npos) << out.str();
  EXPECT_NE(chat.UserPrompt(2).find("use the right arm, gently"), std::string::npos);
  EXPECT_EQ(chat.UserPrompt(2).find("please use the right arm\""), std::string::npos);  // the other branch's words
  std::istringstream ended("");
  operators::TerminalOperator quitter(ended, out, nullptr);
  EXPECT_THROW(agent->RunEpisode("term2", "put the red cube on the blue cube", quitter), operators::OperatorQuit);
}

}  // namespace
}  // namespace kecra::agent
