#include "kecra/agent/agent.hpp"

#include <algorithm>
#include <cctype>

#include "kecra/core/error.hpp"
#include "kecra/llm/llm_error.hpp"
#include "kecra/perception/description.hpp"
#include "kecra/render/image_io.hpp"
#include "kecra/scenario/predicates.hpp"

namespace kecra::agent {
namespace {

using nlohmann::json;
using graph::NodeResult;

constexpr const char* kPlanTasks = "plan_tasks";
constexpr const char* kConfirmTasks = "confirm_tasks";
constexpr const char* kGeneratePoses = "generate_poses";
constexpr const char* kPoseFix = "pose_fix";
constexpr const char* kExecute = "execute";
constexpr const char* kConfirmPoses = "confirm_poses";
constexpr const char* kPromptOnly = "prompt_only";
// The engine's own cap on node executions (Pose Fix and re-asks included), far above the paper's.
constexpr int kEngineStepCap = 400;

// The world as bytes for checkpoints.
class SceneSnapshotter final : public graph::WorldSnapshotter {
 public:
  explicit SceneSnapshotter(sim::SceneState& world) : world_(world) {}
  std::string Save() override { return world_.SaveSnapshot(); }
  void Restore(const std::string& bytes) override { world_.RestoreSnapshot(bytes); }

 private:
  sim::SceneState& world_;
};

// "None." for an empty section, else the lines.
std::string Section(const std::vector<std::string>& lines) {
  if (lines.empty()) return "None.";
  std::string out;
  for (const std::string& line : lines) out += (out.empty() ? "" : "\n") + line;
  return out;
}

std::vector<std::string> Strings(const json& array) {
  std::vector<std::string> out;
  for (const auto& item : array) out.push_back(item.get<std::string>());
  return out;
}

json MessagesJson(const std::vector<llm::ChatMessage>& messages) {
  json out = json::array();
  for (const auto& m : messages) out.push_back({{"role", llm::RoleName(m.role)}, {"content", m.content}});
  return out;
}

std::vector<llm::ChatMessage> MessagesFrom(const json& array) {
  std::vector<llm::ChatMessage> out;
  for (const auto& m : array) out.push_back({llm::ParseRole(m.at("role").get<std::string>()), m.at("content").get<std::string>()});
  return out;
}

}  // namespace

// ---------------------------------------------------------------- the nodes

class KecraAgent::Nodes {
 public:
  Nodes(const AgentParts& parts, const AgentConfig& config, const PromptLibrary& prompts)
      : parts_(parts), config_(config), prompts_(prompts), executor_(*parts.scene, config.executor) {}

  // The current environment description, from the rendered frame (or ground truth).
  std::string Perceive() { return perception::DescribeEnvironment(*parts_.scene, See()); }

  // What perception (or the oracle) finds of the queried objects now.
  perception::PerceptionResult See() {
    return config_.oracle_perception
               ? perception::PerceiveOracle(*parts_.world, config_.queries)
               : parts_.perceiver->Perceive(parts_.renderer->Render(*parts_.world, render::Channels{true, true, false}),
                                            config_.queries);
  }

  // Renders the scene to the image folder for a checkpoint; returns the path (empty if none).
  std::filesystem::path Snapshot(const std::string& thread, const std::string& label) {
    if (config_.image_dir.empty()) return {};
    std::filesystem::create_directories(config_.image_dir);
    const auto path = config_.image_dir / (thread + "_" + label + ".png");
    render::WriteRgb(path, parts_.renderer->Render(*parts_.world).rgb);
    return path;
  }

  // One LLM call, recorded; throws llm::LlmError on failure.
  std::string Call(json& state, const char* node, const std::vector<llm::ChatMessage>& messages) {
    llm::ChatRequest request;
    request.model = config_.model;
    request.messages = messages;
    request.temperature = config_.temperature;
    request.seed = config_.seed;
    request.response_format = llm::ResponseFormat::JsonObject();
    const llm::ChatResponse response = parts_.chat->Complete(request);
    state["record"]["llm_calls"].push_back({{"node", node},
                                             {"messages", MessagesJson(messages)},
                                             {"answer", response.text},
                                             {"finish_reason", response.finish_reason},
                                             {"prompt_tokens", response.usage.prompt_tokens},
                                             {"completion_tokens", response.usage.completion_tokens},
                                             {"latency_s", response.latency_s},
                                             {"from_cache", response.from_cache}});
    return response.text;
  }

  void Visit(json& state, const char* node, json details) {
    state["record"]["node_visits"].push_back({{"node", node}, {"step", state["steps"]}, {"details", std::move(details)}});
  }

  NodeResult Finish(json& state, EpisodeStatus status, const std::string& detail) {
    state["status"] = EpisodeStatusName(status);
    state["detail"] = detail;
    return NodeResult::End();
  }

  // Parses and validates a pose answer; returns the issues (empty: valid) and stores the poses.
  std::vector<std::string> CheckPoses(json& state, const std::string& answer) {
    std::vector<std::string> issues;
    const auto extracted = ExtractJson(answer);
    const motion::PoseListParse parse = motion::ParsePoseList(extracted ? extracted->dump() : answer);
    for (const auto& issue : parse.issues) issues.push_back(issue.reason);
    if (issues.empty()) {
      for (const auto& issue : executor_.Validate(*parts_.world, parse.poses)) issues.push_back(issue.reason);
    }
    if (issues.empty()) {
      json poses = json::array();
      for (const auto& pose : parse.poses) poses.push_back(pose.ToValues());
      state["poses"] = poses;
    }
    for (const auto& issue : issues) state["record"]["validation_errors"].push_back(issue);
    return issues;
  }

  std::vector<llm::ChatMessage> PlanMessages(const json& state) {
    std::vector<std::string> feedback;
    for (const auto& correction : Strings(state["task_feedback"])) {
      feedback.push_back("The operator rejected an earlier plan and said: \"" + correction + "\"");
    }
    return {{llm::Role::kSystem, prompts_.Template("plan_tasks.system")},
            {llm::Role::kUser, prompts_.Render("plan_tasks.user", {{"environment", state["environment"].get<std::string>()},
                                                                    {"examples", Section(Strings(state["task_examples"]))},
                                                                    {"feedback", Section(feedback)},
                                                                    {"instruction", state["instruction"].get<std::string>()}})}};
  }

  NodeResult PlanTasks(json& state, const json*) {
    if (parts_.retrieval && state["task_examples"].empty() && state["task_round"] == 0) {
      const std::string examples = parts_.retrieval->PlanExamples(state["instruction"], state["environment"]);
      if (!examples.empty()) state["task_examples"].push_back(examples);
    }
    std::vector<llm::ChatMessage> messages = PlanMessages(state);
    if (state.contains("task_reask")) {  // a malformed answer: show it and its problems
      messages.push_back({llm::Role::kAssistant, state["task_reask"]["answer"]});
      messages.push_back({llm::Role::kUser, prompts_.Render("task_reask.user", {{"previous_answer", state["task_reask"]["answer"]},
                                                                                {"errors", state["task_reask"]["errors"]}})});
    }
    std::string answer;
    try {
      answer = Call(state, kPlanTasks, messages);
    } catch (const llm::LlmError& e) {
      return Finish(state, EpisodeStatus::kLlmError, e.what());
    }
    const TaskListParse parse = ParseTaskList(answer);
    if (!parse.ok()) {
      Visit(state, kPlanTasks, {{"malformed", parse.errors}});
      for (const auto& error : parse.errors) state["record"]["validation_errors"].push_back(error);
      if (state["task_reasks"].get<int>() >= config_.max_task_reasks) {
        return Finish(state, EpisodeStatus::kInvalidOutput, "the task list stayed malformed after " +
                                                               std::to_string(config_.max_task_reasks) + " re-asks: " + parse.errors[0]);
      }
      state["task_reasks"] = state["task_reasks"].get<int>() + 1;
      state["task_reask"] = {{"answer", answer}, {"errors", Section(parse.errors)}};
      return NodeResult::Goto(kPlanTasks);
    }
    state.erase("task_reask");
    json tasks = json::array();
    for (const auto& task : parse.tasks) tasks.push_back(task.ToJson());
    state["tasks"] = tasks;
    state["steps"] = state["steps"].get<int>() + 1;
    Visit(state, kPlanTasks, {{"tasks", tasks}});
    return NodeResult::Goto(kConfirmTasks);
  }

  NodeResult ConfirmTasks(json& state, const json* answer) {
    if (!answer) return NodeResult::Interrupt({{"checkpoint", kConfirmTasks}, {"tasks", state["tasks"]}});
    const bool approved = answer->value("approved", false);
    const std::string correction = answer->value("correction", "");
    if (!approved && correction.empty()) {
      state["record"]["operator_answers"].push_back({{"node", kConfirmTasks}, {"ignored", "empty answer"}});
      return NodeResult::Interrupt({{"checkpoint", kConfirmTasks}, {"tasks", state["tasks"]},
                                    {"message", "the answer was empty: approve, or say what is wrong"}});
    }
    state["steps"] = state["steps"].get<int>() + 1;
    state["record"]["operator_answers"].push_back({{"node", kConfirmTasks}, {"approved", approved}, {"correction", correction}});
    Visit(state, kConfirmTasks, {{"approved", approved}});
    if (approved) return NodeResult::Goto(kGeneratePoses);
    if (state["steps"].get<int>() + 2 > config_.step_cap) return Finish(state, EpisodeStatus::kStepCap, "step cap reached at Confirm Tasks");
    state["task_feedback"].push_back(correction);
    state["task_round"] = state["task_round"].get<int>() + 1;
    state["task_reasks"] = 0;
    if (parts_.retrieval) {
      const std::string examples = parts_.retrieval->TaskCorrectionExamples(state["instruction"], correction);
      if (!examples.empty()) state["task_examples"].push_back(examples);
    }
    return NodeResult::Goto(kPlanTasks);
  }

  std::vector<llm::ChatMessage> PoseMessages(const json& state) {
    std::vector<std::string> feedback;
    for (const auto& correction : Strings(state["pose_feedback"])) {
      feedback.push_back("After the previous execution the operator said: \"" + correction + "\"");
    }
    return {{llm::Role::kSystem, prompts_.Template("generate_poses.system")},
            {llm::Role::kUser,
             prompts_.Render("generate_poses.user", {{"environment", state["environment"].get<std::string>()},
                                                     {"tasks", json{{"tasks", state["tasks"]}}.dump()},
                                                     {"examples", Section(Strings(state["pose_examples"]))},
                                                     {"feedback", Section(feedback)},
                                                     {"instruction", state["instruction"].get<std::string>()}})}};
  }

  NodeResult GeneratePoses(json& state, const json*) {
    const std::vector<llm::ChatMessage> messages = PoseMessages(state);
    std::string answer;
    try {
      answer = Call(state, kGeneratePoses, messages);
    } catch (const llm::LlmError& e) {
      return Finish(state, EpisodeStatus::kLlmError, e.what());
    }
    state["steps"] = state["steps"].get<int>() + 1;
    state["fixes_this_round"] = 0;
    state["pose_conversation"] = MessagesJson(messages);
    state["pose_conversation"].push_back({{"role", "assistant"}, {"content", answer}});
    const auto issues = CheckPoses(state, answer);
    Visit(state, kGeneratePoses, {{"valid", issues.empty()}});
    if (issues.empty()) return NodeResult::Goto(kExecute);
    state["pose_issues"] = issues;
    return NodeResult::Goto(kPoseFix);
  }

  NodeResult PoseFix(json& state, const json*) {
    if (state["fixes_this_round"].get<int>() >= config_.max_pose_fixes) {
      return Finish(state, EpisodeStatus::kInvalidOutput,
                    "the pose list was still invalid after " + std::to_string(config_.max_pose_fixes) +
                        " fixes: " + Strings(state["pose_issues"]).front());
    }
    std::vector<llm::ChatMessage> messages = MessagesFrom(state["pose_conversation"]);
    const std::string previous = messages.back().content;
    messages.push_back({llm::Role::kUser, prompts_.Render("pose_fix.user", {{"previous_answer", previous},
                                                                            {"errors", Section(Strings(state["pose_issues"]))}})});
    std::string answer;
    try {
      answer = Call(state, kPoseFix, messages);
    } catch (const llm::LlmError& e) {
      return Finish(state, EpisodeStatus::kLlmError, e.what());
    }
    state["fixes"] = state["fixes"].get<int>() + 1;
    state["fixes_this_round"] = state["fixes_this_round"].get<int>() + 1;
    messages.push_back({llm::Role::kAssistant, answer});
    state["pose_conversation"] = MessagesJson(messages);
    const auto issues = CheckPoses(state, answer);
    Visit(state, kPoseFix, {{"valid", issues.empty()}, {"issues", issues}});
    if (issues.empty()) return NodeResult::Goto(kExecute);
    state["pose_issues"] = issues;
    return NodeResult::Goto(kPoseFix);
  }

  // Runs the validated poses; the report stays with the agent for the Confirm Poses review.
  NodeResult Execute(json& state, const json*) {
    std::vector<motion::Pose> poses = motion::ParsePoseList(state["poses"].dump()).poses;
    // Scheduled perturbations happen once per episode, in its first execution.
    const bool first = state["record"]["executions"].empty();
    last_execution_ = executor_.Execute(*parts_.world, poses, first ? parts_.slips : std::vector<motion::SlipEvent>{});
    json events = json::array();
    for (const auto& event : last_execution_.events) events.push_back({{"t", event.time}, {"pose", event.pose_index}, {"text", event.text}});
    state["record"]["executions"].push_back({{"status", motion::ExecutionStatusName(last_execution_.status)},
                                             {"events", events},
                                             {"sim_seconds", last_execution_.sim_seconds},
                                             {"wall_seconds", last_execution_.wall_seconds}});
    state["last_events"] = events;
    Visit(state, kExecute, {{"status", motion::ExecutionStatusName(last_execution_.status)}});
    if (last_execution_.status == motion::ExecutionStatus::kSimulationError) {
      return Finish(state, EpisodeStatus::kSimulationError, last_execution_.issues.empty() ? "" : last_execution_.issues[0].reason);
    }
    parts_.world->StepFor(0.3);  // let what was placed come to rest before anyone judges it
    if (config_.mode == AgentMode::kPromptOnly) return Judge(state);
    return NodeResult::Goto(kConfirmPoses);
  }

  NodeResult ConfirmPoses(json& state, const json* answer) {
    if (!answer) return NodeResult::Interrupt({{"checkpoint", kConfirmPoses}, {"poses", state["poses"]}, {"events", state["last_events"]}});
    const bool approved = answer->value("approved", false);
    const std::string correction = answer->value("correction", "");
    if (!approved && correction.empty()) {
      state["record"]["operator_answers"].push_back({{"node", kConfirmPoses}, {"ignored", "empty answer"}});
      return NodeResult::Interrupt({{"checkpoint", kConfirmPoses}, {"poses", state["poses"]}, {"events", state["last_events"]},
                                    {"message", "the answer was empty: approve, or say what is wrong"}});
    }
    state["steps"] = state["steps"].get<int>() + 1;
    state["record"]["operator_answers"].push_back({{"node", kConfirmPoses}, {"approved", approved}, {"correction", correction}});
    Visit(state, kConfirmPoses, {{"approved", approved}});
    if (approved) return Judge(state);
    if (state["steps"].get<int>() + 2 > config_.step_cap) return Finish(state, EpisodeStatus::kStepCap, "step cap reached at Confirm Poses");
    state["pose_feedback"].push_back(correction);
    state["pose_round"] = state["pose_round"].get<int>() + 1;
    if (parts_.retrieval) {
      const std::string examples = parts_.retrieval->PoseCorrectionExamples(state["instruction"], correction);
      if (!examples.empty()) state["pose_examples"].push_back(examples);
    }
    state["environment"] = Perceive();  // the world changed: plan from what the camera sees now
    return NodeResult::Goto(kGeneratePoses);
  }

  NodeResult PromptOnly(json& state, const json*) {
    const std::vector<llm::ChatMessage> messages = {
        {llm::Role::kSystem, prompts_.Template("prompt_only.system")},
        {llm::Role::kUser, prompts_.Render("prompt_only.user", {{"demonstrations", config_.demonstrations.empty() ? "None." : config_.demonstrations},
                                                                {"environment", state["environment"].get<std::string>()},
                                                                {"instruction", state["instruction"].get<std::string>()}})}};
    std::string answer;
    try {
      answer = Call(state, kPromptOnly, messages);
    } catch (const llm::LlmError& e) {
      return Finish(state, EpisodeStatus::kLlmError, e.what());
    }
    state["steps"] = 1;
    const auto issues = CheckPoses(state, answer);
    Visit(state, kPromptOnly, {{"valid", issues.empty()}});
    if (!issues.empty()) return Finish(state, EpisodeStatus::kInvalidOutput, issues.front());
    return NodeResult::Goto(kExecute);
  }

  // The end of an episode: the goal's predicates on the physics state decide success.
  NodeResult Judge(json& state) {
    if (!parts_.goal) return Finish(state, EpisodeStatus::kSuccess, "approved by the operator");
    const scenario::GoalResult goal = scenario::EvaluateGoal(*parts_.goal, *parts_.scene, *parts_.world);
    std::string detail;
    for (const auto& result : goal.results) detail += (detail.empty() ? "" : "; ") + result.reason;
    return Finish(state, goal.all_hold ? EpisodeStatus::kSuccess : EpisodeStatus::kGoalNotMet, detail);
  }

  const motion::ExecutionReport& last_execution() const { return last_execution_; }

 private:
  const AgentParts& parts_;
  const AgentConfig& config_;
  const PromptLibrary& prompts_;
  motion::Executor executor_;
  motion::ExecutionReport last_execution_;
};

// ---------------------------------------------------------------- the agent

KecraAgent::KecraAgent(AgentParts parts, AgentConfig config, PromptLibrary prompts)
    : parts_(std::move(parts)), config_(std::move(config)), prompts_(std::move(prompts)) {
  if (!parts_.scene || !parts_.world || !parts_.chat || !parts_.checkpoints ||
      (!config_.oracle_perception && (!parts_.renderer || !parts_.perceiver))) {
    throw InputError("the agent needs a scene, a world, a chat model, a checkpoint store and (unless oracle "
                     "perception) a renderer and a perceiver");
  }
  if (config_.mode != AgentMode::kKecra) parts_.retrieval = nullptr;
  if (config_.queries.empty()) {
    for (const auto& object : parts_.scene->objects()) config_.queries.push_back(object.display_name);
  }
  nodes_ = std::make_unique<Nodes>(parts_, config_, prompts_);
  Nodes* n = nodes_.get();
  const auto bind = [n](NodeResult (Nodes::*fn)(json&, const json*)) {
    return [n, fn](json& state, const json* answer) { return (n->*fn)(state, answer); };
  };
  const std::string end = graph::kEnd;
  if (config_.mode == AgentMode::kPromptOnly) {
    graph_.AddNode(kPromptOnly, bind(&Nodes::PromptOnly), {kExecute, end});
    graph_.AddNode(kExecute, bind(&Nodes::Execute), {end});
    graph_.SetEntry(kPromptOnly);
  } else {
    graph_.AddNode(kPlanTasks, bind(&Nodes::PlanTasks), {kPlanTasks, kConfirmTasks, end});
    graph_.AddNode(kConfirmTasks, bind(&Nodes::ConfirmTasks), {kPlanTasks, kGeneratePoses, end});
    graph_.AddNode(kGeneratePoses, bind(&Nodes::GeneratePoses), {kExecute, kPoseFix, end});
    graph_.AddNode(kPoseFix, bind(&Nodes::PoseFix), {kPoseFix, kExecute, end});
    graph_.AddNode(kExecute, bind(&Nodes::Execute), {kConfirmPoses, end});
    graph_.AddNode(kConfirmPoses, bind(&Nodes::ConfirmPoses), {kGeneratePoses, end});
    graph_.SetEntry(kPlanTasks);
  }
  snapshotter_ = std::make_unique<SceneSnapshotter>(*parts_.world);
  runner_ = std::make_unique<graph::Runner>(graph_, *parts_.checkpoints, snapshotter_.get(), kEngineStepCap);
}

KecraAgent::~KecraAgent() = default;

namespace {

// Lower-case words of a text.
std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> words(1);
  for (unsigned char c : text) {
    if (std::isalnum(c)) words.back() += static_cast<char>(std::tolower(c));
    else if (!words.back().empty()) words.emplace_back();
  }
  if (words.back().empty()) words.pop_back();
  return words;
}

// True when the instruction names the object: every word of its name but the last (its colour,
// "beer") appears, or the whole name when it is one word ("gear").
bool Names(const std::vector<std::string>& instruction, const std::string& object) {
  std::vector<std::string> name = Words(object);
  if (name.size() > 1) name.pop_back();
  for (const std::string& word : name) {
    if (std::find(instruction.begin(), instruction.end(), word) == instruction.end()) return false;
  }
  return !name.empty();
}

}  // namespace

graph::RunOutcome KecraAgent::Start(const std::string& thread_id, const std::string& instruction) {
  if (instruction.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError("the instruction is empty; say what the arms should do, e.g. \"put the red cube on the blue cube\"");
  }
  // The instruction must name something the camera sees; nothing is run or stored otherwise.
  const perception::PerceptionResult seen = nodes_->See();
  const std::vector<std::string> words = Words(instruction);
  std::string in_view;
  bool named = false;
  for (const auto& object : seen.objects) {
    in_view += (in_view.empty() ? "" : ", ") + object.name;
    named = named || Names(words, object.name);
  }
  if (!named) {
    throw InputError("the instruction \"" + instruction + "\" names no object in view (in view: " +
                     (in_view.empty() ? std::string("nothing") : in_view) + ")");
  }
  json state = {{"mode", AgentModeName(config_.mode)}, {"instruction", instruction},
                {"environment", perception::DescribeEnvironment(*parts_.scene, seen)},
                {"tasks", json::array()}, {"poses", json::array()}, {"task_feedback", json::array()},
                {"pose_feedback", json::array()}, {"task_examples", json::array()}, {"pose_examples", json::array()},
                {"steps", 0}, {"fixes", 0}, {"fixes_this_round", 0}, {"task_reasks", 0}, {"task_round", 0},
                {"pose_round", 0}, {"last_events", json::array()}, {"status", ""}, {"detail", ""},
                {"record", {{"node_visits", json::array()}, {"llm_calls", json::array()}, {"operator_answers", json::array()},
                            {"validation_errors", json::array()}, {"executions", json::array()}}}};
  return runner_->Start(thread_id, std::move(state));
}

graph::RunOutcome KecraAgent::Answer(const std::string& thread_id, const OperatorAnswer& answer) {
  return runner_->Resume(thread_id, json{{"approved", answer.approved}, {"correction", answer.correction}});
}

graph::RunOutcome KecraAgent::Rewind(std::int64_t checkpoint_id, const std::optional<OperatorAnswer>& answer) {
  if (!answer) return runner_->ResumeFrom(checkpoint_id, nullptr);
  const json value{{"approved", answer->approved}, {"correction", answer->correction}};
  return runner_->ResumeFrom(checkpoint_id, &value);
}

OperatorAnswer KecraAgent::Ask(const graph::RunOutcome& outcome, Operator& op) {
  const json& state = outcome.state;
  std::vector<SubTask> tasks = ParseTaskList(json{{"tasks", state["tasks"]}}.dump()).tasks;
  const std::string where = outcome.interrupt.value("checkpoint", "");
  const int round = state[where == kConfirmTasks ? "task_round" : "pose_round"].get<int>();
  const std::string label = where + "_" + std::to_string(round);
  if (outcome.interrupt.contains("message")) op.Notify(outcome.interrupt["message"]);
  if (where == kConfirmTasks) {
    TaskReview review{state["instruction"], state["environment"], tasks, nodes_->Snapshot(outcome.thread_id, label), round,
                      outcome.thread_id, outcome.checkpoint_id};
    return op.ReviewTasks(review);
  }
  PoseReview review;
  review.instruction = state["instruction"];
  review.tasks = tasks;
  review.poses = motion::ParsePoseList(state["poses"].dump()).poses;
  review.execution = &nodes_->last_execution();
  review.world = parts_.world;
  review.image = nodes_->Snapshot(outcome.thread_id, label);
  review.round = round;
  review.thread_id = outcome.thread_id;
  review.checkpoint_id = outcome.checkpoint_id;
  return op.ReviewPoses(review);
}

EpisodeResult KecraAgent::ResultOf(const graph::RunOutcome& outcome) const {
  const json& state = outcome.state;
  EpisodeResult result;
  result.thread_id = outcome.thread_id;
  result.steps = state.value("steps", 0);
  result.fixes = state.value("fixes", 0);
  result.record = state.value("record", json::object());
  result.llm_calls = static_cast<int>(result.record.value("llm_calls", json::array()).size());
  if (outcome.status == graph::RunStatus::kStepCap) {
    result.status = EpisodeStatus::kStepCap;
    result.detail = "the engine's node cap was reached";
  } else {
    result.status = ParseEpisodeStatus(state.value("status", "")).value_or(EpisodeStatus::kGoalNotMet);
    result.detail = state.value("detail", "");
  }
  return result;
}

graph::RunOutcome KecraAgent::AsItWas(std::int64_t checkpoint_id) {
  const graph::Checkpoint checkpoint = parts_.checkpoints->Get(checkpoint_id);
  if (checkpoint.world_snapshot) parts_.world->RestoreSnapshot(*checkpoint.world_snapshot);
  graph::RunOutcome as_was;
  as_was.status = checkpoint.info.status == graph::CheckpointStatus::kInterrupted ? graph::RunStatus::kInterrupted
                                                                                  : graph::RunStatus::kEnded;
  as_was.thread_id = checkpoint.info.thread_id;
  as_was.checkpoint_id = checkpoint_id;
  as_was.node = checkpoint.info.node;
  as_was.state = checkpoint.state;
  as_was.interrupt = checkpoint.interrupt;
  return as_was;
}

EpisodeResult KecraAgent::Drive(graph::RunOutcome outcome, Operator& op, std::int64_t rewinding) {
  while (outcome.status == graph::RunStatus::kInterrupted) {
    const OperatorAnswer answer = Ask(outcome, op);
    if (answer.rewind_to) {  // a person went back to an earlier checkpoint
      try {
        const graph::Checkpoint target = parts_.checkpoints->Get(*answer.rewind_to);
        if (target.info.thread_id != outcome.thread_id) {
          throw InputError("checkpoint " + std::to_string(*answer.rewind_to) + " belongs to thread '" +
                           target.info.thread_id + "', not '" + outcome.thread_id + "'");
        }
        if (target.info.status == graph::CheckpointStatus::kInterrupted) {
          outcome = AsItWas(*answer.rewind_to);
          rewinding = *answer.rewind_to;
        } else {
          outcome = Rewind(*answer.rewind_to, std::nullopt);
          rewinding = 0;
        }
      } catch (const InputError& e) {
        op.Notify(e.what());
      }
      continue;
    }
    outcome = rewinding > 0 ? Rewind(rewinding, answer) : Answer(outcome.thread_id, answer);
    rewinding = 0;
  }
  return ResultOf(outcome);
}

EpisodeResult KecraAgent::RunEpisode(const std::string& thread_id, const std::string& instruction, Operator& op) {
  return Drive(Start(thread_id, instruction), op);
}

EpisodeResult KecraAgent::RewindTo(std::int64_t checkpoint_id, Operator& op) {
  const graph::Checkpoint checkpoint = parts_.checkpoints->Get(checkpoint_id);
  if (checkpoint.info.status != graph::CheckpointStatus::kInterrupted) return Drive(Rewind(checkpoint_id, std::nullopt), op);
  // The operator answers the checkpoint again, seeing the world as it was then.
  return Drive(AsItWas(checkpoint_id), op, checkpoint_id);
}

EpisodeResult KecraAgent::ResumeThread(const std::string& thread_id, Operator& op) {
  return Drive(runner_->Continue(thread_id), op);
}

// ---------------------------------------------------------------- ScriptedAnswers

OperatorAnswer ScriptedAnswers::Next(const char* where) {
  if (next_ >= answers_.size()) {
    throw InputError(std::string("the scripted answer list ran out at ") + where + " (after " +
                     std::to_string(answers_.size()) + " answers)");
  }
  return answers_[next_++];
}

OperatorAnswer ScriptedAnswers::ReviewTasks(const TaskReview&) { return Next("Confirm Tasks"); }
OperatorAnswer ScriptedAnswers::ReviewPoses(const PoseReview&) { return Next("Confirm Poses"); }

}  // namespace kecra::agent
