#include "kecra/agent/agent.hpp"

#include <algorithm>
#include <cctype>

#include "kecra/core/error.hpp"
#include "kecra/core/log.hpp"
#include "kecra/core/stage_clock.hpp"
#include "kecra/core/text.hpp"
#include "kecra/llm/llm_error.hpp"
#include "kecra/perception/description.hpp"
#include "kecra/perception/lexicon.hpp"
#include "kecra/render/image_io.hpp"
#include "kecra/vocab/answer.hpp"

namespace kecra::agent {
namespace {

using nlohmann::json;
using graph::NodeResult;
using dialogue::OperatorAnswer;

constexpr const char* kPlanTasks = "plan_tasks";
constexpr const char* kConfirmTasks = "confirm_tasks";
constexpr const char* kGeneratePoses = "generate_poses";
constexpr const char* kPoseFix = "pose_fix";
constexpr const char* kExecute = "execute";
constexpr const char* kConfirmPoses = "confirm_poses";
constexpr const char* kPromptOnly = "prompt_only";
// The engine's own cap on node executions (Pose Fix and re-asks included), far above the paper's.
constexpr int kEngineStepCap = 400;
// Simulated seconds the world runs after an execution so that what was placed comes to rest.
constexpr double kSettleAfterExecution = 0.3;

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
std::string Section(const std::vector<std::string>& lines) { return lines.empty() ? "None." : Join(lines, "\n"); }

// The worded problems of a pose answer.
std::vector<std::string> Texts(const std::vector<vocab::PoseIssue>& issues) {
  std::vector<std::string> out;
  for (const auto& issue : issues) out.push_back(issue.Text());
  return out;
}

json AnswerJson(const OperatorAnswer& answer) { return {{"approved", answer.approved}, {"correction", answer.correction}}; }

// True when the instruction names the object as perception reads names: by its colour (or a
// colour alias: "scarlet" for red) when it has one, else by its noun (or a noun alias: "can").
bool Names(const std::vector<std::string>& instruction, const std::string& object) {
  static const perception::Lexicon lexicon = perception::Lexicon::LoadDefault();
  std::optional<int> colour, noun;
  for (const std::string& word : Words(object)) colour = colour ? colour : lexicon.FindColour(word);
  noun = lexicon.FindNoun(object);
  for (std::size_t i = 0; i < instruction.size(); ++i) {
    if (colour && lexicon.FindColour(instruction[i]) == colour) return true;
    if (colour) continue;
    if (noun && lexicon.FindNoun(instruction[i]) == noun) return true;
    if (noun && i + 1 < instruction.size() && lexicon.FindNoun(instruction[i] + " " + instruction[i + 1]) == noun) return true;
  }
  return false;
}

// A thread id as a file name: every character but letters, digits, '-' and '.' becomes '_'
// (Table 1 thread ids hold '/').
std::string FileNameOf(const std::string& thread_id) {
  std::string out = thread_id;
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (!(u < 128 && (std::isalnum(u) || c == '-' || c == '.'))) c = '_';
  }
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
    const auto path = config_.image_dir / (FileNameOf(thread) + "_" + label + ".png");
    render::WriteRgb(path, parts_.renderer->Render(*parts_.world).rgb);
    return path;
  }

  // One LLM call, recorded; throws llm::LlmError on failure.
  std::string Call(AgentState& state, const char* node, const std::vector<llm::ChatMessage>& messages) {
    llm::ChatRequest request;
    request.model = config_.model;
    request.messages = messages;
    request.temperature = config_.temperature;
    request.seed = config_.seed;
    request.response_format = llm::ResponseFormat::JsonObject();
    LlmCall call;
    call.node = node;
    call.messages = messages;
    try {
      const StageTimer timer(Stage::kPlanner);
      llm::ChatResponse response = parts_.chat->Complete(request);
      call.answer = vocab::KeptAnswer(std::move(response.text));  // bounded wherever it goes next
      call.finish_reason = std::move(response.finish_reason);
      call.prompt_tokens = response.usage.prompt_tokens;
      call.completion_tokens = response.usage.completion_tokens;
      call.latency_s = response.latency_s;
      call.from_cache = response.from_cache;
      call.attempts = response.attempts;
      call.faults = std::move(response.faults);
    } catch (const llm::LlmError& e) {  // recorded with its faults, then the node ends the episode
      call.error = e.kind();
      call.error_message = e.what();
      call.attempts = static_cast<int>(e.faults().size());
      call.faults = e.faults();
      state.llm_calls.push_back(std::move(call));
      throw;
    }
    state.llm_calls.push_back(call);
    return call.answer;
  }

  static void Visit(AgentState& state, const char* node, std::string outcome) {
    state.visits.push_back({node, state.steps, std::move(outcome)});
  }

  static NodeResult Finish(AgentState& state, EpisodeStatus status, const std::string& detail) {
    state.status = status;
    state.detail = detail;
    return NodeResult::End();
  }

  // Asks long-term memory (when there is one) and records what it gave; returns the examples.
  template <typename Ask>
  std::string Retrieve(AgentState& state, RetrievalPoint point, const std::string& query, Ask ask) {
    if (!parts_.memory) return "";
    Retrieved found = ask(*parts_.memory);
    state.retrievals.push_back({point, query, found.examples, std::move(found.hits)});
    return found.examples;
  }

  // Parses and validates a pose answer; returns the problems (empty: valid) and stores the poses.
  std::vector<vocab::PoseIssue> CheckPoses(AgentState& state, const std::string& answer) {
    const auto extracted = vocab::ExtractJson(answer);
    // An answer over the bound is refused whole, even when a pose list could be found in it.
    const vocab::PoseListParse parse = vocab::ParsePoseList(extracted && !vocab::AnswerTooLong(answer) ? extracted->dump() : answer);
    std::vector<vocab::PoseIssue> issues = parse.issues;
    if (issues.empty()) issues = executor_.Validate(*parts_.world, parse.poses);
    if (issues.empty()) state.poses = parse.poses;
    for (const auto& text : Texts(issues)) state.validation_errors.push_back(text);
    return issues;
  }

  std::vector<llm::ChatMessage> PlanMessages(const AgentState& state) {
    std::vector<std::string> feedback;
    for (const auto& correction : state.task_feedback) {
      feedback.push_back("The operator rejected an earlier plan and said: \"" + correction + "\"");
    }
    return {{llm::Role::kSystem, prompts_.Template("plan_tasks.system")},
            {llm::Role::kUser,
             prompts_.Render("plan_tasks.user", {{"environment", state.environment},
                                                 {"examples", Section(state.task_examples)},
                                                 {"previous_plan", state.task_round > 0 ? vocab::FormatTaskList(state.tasks) : "None."},
                                                 {"feedback", Section(feedback)},
                                                 {"instruction", state.instruction}})}};
  }

  NodeResult PlanTasks(AgentState& state, const json*) {
    if (state.task_examples.empty() && state.task_round == 0) {
      const std::string examples = Retrieve(state, RetrievalPoint::kPlanTasks, state.instruction,
                                            [&](LongTermMemory& r) { return r.PlanExamples(state.instruction, state.environment); });
      if (!examples.empty()) state.task_examples.push_back(examples);
    }
    std::vector<llm::ChatMessage> messages = PlanMessages(state);
    if (state.task_reask) {  // a malformed answer: show it and its problems
      messages.push_back({llm::Role::kAssistant, state.task_reask->answer});
      messages.push_back({llm::Role::kUser, prompts_.Render("task_reask.user", {{"previous_answer", state.task_reask->answer},
                                                                                {"errors", Section(state.task_reask->errors)}})});
    }
    const std::string answer = Call(state, kPlanTasks, messages);
    const vocab::TaskListParse parse = vocab::ParseTaskList(answer);
    if (!parse.ok()) {
      Visit(state, kPlanTasks, std::to_string(parse.errors.size()) + " problems in the task list");
      state.validation_errors.insert(state.validation_errors.end(), parse.errors.begin(), parse.errors.end());
      if (state.task_reasks >= config_.max_task_reasks) {
        return Finish(state, EpisodeStatus::kInvalidOutput, "the task list stayed malformed after " +
                                                               std::to_string(config_.max_task_reasks) + " re-asks: " + parse.errors[0]);
      }
      ++state.task_reasks;
      state.task_reask = TaskReask{answer, parse.errors};
      return NodeResult::Goto(kPlanTasks);
    }
    state.task_reask.reset();
    state.tasks = parse.tasks;
    state.task_lists.push_back(parse.tasks);
    ++state.steps;
    Visit(state, kPlanTasks, std::to_string(parse.tasks.size()) + " tasks");
    return NodeResult::Goto(kConfirmTasks);
  }

  // The answer at a confirm node, or nullopt (and a record) when it was empty and must be asked again.
  static std::optional<OperatorAnswer> Accept(AgentState& state, const char* node, const json& value) {
    const OperatorAnswer answer{value.value("approved", false), value.value("correction", ""), std::nullopt};
    if (!answer.approved && answer.correction.empty()) {
      state.answers.push_back({node, false, "", true});
      return std::nullopt;
    }
    ++state.steps;
    state.answers.push_back({node, answer.approved, answer.correction, false});
    Visit(state, node, answer.approved ? "approved" : "corrected");
    return answer;
  }

  static NodeResult AskAgain(const char* node) {
    return NodeResult::Interrupt({{"checkpoint", node}, {"message", "the answer was empty: approve, or say what is wrong"}});
  }

  NodeResult ConfirmTasks(AgentState& state, const json* value) {
    if (!value) return NodeResult::Interrupt({{"checkpoint", kConfirmTasks}});
    const auto answer = Accept(state, kConfirmTasks, *value);
    if (!answer) return AskAgain(kConfirmTasks);
    if (answer->approved) return NodeResult::Goto(kGeneratePoses);
    if (state.steps + 2 > config_.step_cap) return Finish(state, EpisodeStatus::kStepCap, "step cap reached at Confirm Tasks");
    state.task_feedback.push_back(answer->correction);
    ++state.task_round;
    state.task_reasks = 0;
    const std::string examples = Retrieve(state, RetrievalPoint::kConfirmTasks, answer->correction, [&](LongTermMemory& r) {
      return r.TaskCorrectionExamples(state.instruction, answer->correction);
    });
    if (!examples.empty()) state.task_examples.push_back(examples);
    return NodeResult::Goto(kPlanTasks);
  }

  std::vector<llm::ChatMessage> PoseMessages(const AgentState& state) {
    std::vector<std::string> feedback;
    for (const auto& correction : state.pose_feedback) {
      feedback.push_back("After the previous execution the operator said: \"" + correction + "\"");
    }
    return {{llm::Role::kSystem, prompts_.Template("generate_poses.system")},
            {llm::Role::kUser, prompts_.Render("generate_poses.user", {{"environment", state.environment},
                                                                       {"tasks", vocab::FormatTaskList(state.tasks)},
                                                                       {"examples", Section(state.pose_examples)},
                                                                       {"feedback", Section(feedback)},
                                                                       {"instruction", state.instruction}})}};
  }

  // After a pose answer: execute it, or show the model its problems (Pose Fix).
  NodeResult RouteAfterPoses(AgentState& state, const char* node, const std::string& answer) {
    state.pose_issues = CheckPoses(state, answer);
    Visit(state, node, state.pose_issues.empty() ? "valid" : std::to_string(state.pose_issues.size()) + " problems");
    return NodeResult::Goto(state.pose_issues.empty() ? kExecute : kPoseFix);
  }

  NodeResult GeneratePoses(AgentState& state, const json*) {
    const std::vector<llm::ChatMessage> messages = PoseMessages(state);
    const std::string answer = Call(state, kGeneratePoses, messages);
    ++state.steps;
    state.fixes_this_round = 0;
    state.pose_conversation = messages;
    state.pose_conversation.push_back({llm::Role::kAssistant, answer});
    return RouteAfterPoses(state, kGeneratePoses, answer);
  }

  NodeResult PoseFix(AgentState& state, const json*) {
    if (state.fixes_this_round >= config_.max_pose_fixes) {
      return Finish(state, EpisodeStatus::kInvalidOutput, "the pose list was still invalid after " +
                                                             std::to_string(config_.max_pose_fixes) +
                                                             " fixes: " + state.pose_issues.front().Text());
    }
    std::vector<llm::ChatMessage> messages = state.pose_conversation;
    const std::string previous = messages.back().content;
    messages.push_back({llm::Role::kUser, prompts_.Render("pose_fix.user", {{"previous_answer", previous},
                                                                            {"errors", Section(Texts(state.pose_issues))}})});
    const std::string answer = Call(state, kPoseFix, messages);
    ++state.fixes;
    ++state.fixes_this_round;
    state.pose_fix_events.push_back({state.pose_round, Texts(state.pose_issues)});
    messages.push_back({llm::Role::kAssistant, answer});
    state.pose_conversation = messages;
    return RouteAfterPoses(state, kPoseFix, answer);
  }

  // Runs the validated poses; the report goes into the state for the Confirm Poses review.
  NodeResult Execute(AgentState& state, const json*) {
    // Scheduled perturbations happen once per episode, in its first execution.
    const bool first = state.executions.empty();
    ExecutionRecord record{state.poses, executor_.Execute(*parts_.world, state.poses,
                                                          first ? parts_.slips : std::vector<motion::SlipEvent>{})};
    const motion::ExecutionReport& report = record.report;
    state.executions.push_back(record);
    Visit(state, kExecute, motion::ExecutionStatusName(report.status));
    if (report.status == motion::ExecutionStatus::kSimulationError) {
      return Finish(state, EpisodeStatus::kSimulationError, report.issues.empty() ? "" : report.issues[0].Text());
    }
    parts_.world->StepFor(kSettleAfterExecution);
    if (config_.mode == AgentMode::kPromptOnly) {
      return Finish(state, EpisodeStatus::kExecuted, "the one-shot plan was executed (prompt-only: no review)");
    }
    return NodeResult::Goto(kConfirmPoses);
  }

  NodeResult ConfirmPoses(AgentState& state, const json* value) {
    if (!value) return NodeResult::Interrupt({{"checkpoint", kConfirmPoses}});
    const auto answer = Accept(state, kConfirmPoses, *value);
    if (!answer) return AskAgain(kConfirmPoses);
    if (answer->approved) return Finish(state, EpisodeStatus::kApproved, "approved by the operator");
    if (state.steps + 2 > config_.step_cap) return Finish(state, EpisodeStatus::kStepCap, "step cap reached at Confirm Poses");
    state.pose_feedback.push_back(answer->correction);
    ++state.pose_round;
    const std::string examples = Retrieve(state, RetrievalPoint::kConfirmPoses, answer->correction, [&](LongTermMemory& r) {
      return r.PoseCorrectionExamples(state.instruction, answer->correction);
    });
    if (!examples.empty()) state.pose_examples.push_back(examples);
    state.environment = Perceive();  // the world changed: plan from what the camera sees now
    state.environments.push_back(state.environment);
    return NodeResult::Goto(kGeneratePoses);
  }

  // The prompt-only prompt's demonstrations section: none at all when there are none to show.
  static std::string DemonstrationsSection(const std::string& demonstrations) {
    return Trim(demonstrations).empty() ? std::string() : "## Demonstrations\n" + Trim(demonstrations) + "\n\n";
  }

  NodeResult PromptOnly(AgentState& state, const json*) {
    const std::vector<llm::ChatMessage> messages = {
        {llm::Role::kSystem, prompts_.Template("prompt_only.system")},
        {llm::Role::kUser, prompts_.Render("prompt_only.user", {{"demonstrations", DemonstrationsSection(config_.demonstrations)},
                                                                {"environment", state.environment},
                                                                {"instruction", state.instruction}})}};
    const std::string answer = Call(state, kPromptOnly, messages);
    state.steps = 1;
    state.pose_issues = CheckPoses(state, answer);
    Visit(state, kPromptOnly, state.pose_issues.empty() ? "valid" : std::to_string(state.pose_issues.size()) + " problems");
    if (!state.pose_issues.empty()) return Finish(state, EpisodeStatus::kInvalidOutput, state.pose_issues.front().Text());
    return NodeResult::Goto(kExecute);
  }

 private:
  const AgentParts& parts_;
  const AgentConfig& config_;
  const PromptLibrary& prompts_;
  motion::Executor executor_;
};

// ---------------------------------------------------------------- the agent

KecraAgent::KecraAgent(AgentParts parts, AgentConfig config, PromptLibrary prompts)
    : parts_(std::move(parts)), config_(std::move(config)), prompts_(std::move(prompts)) {
  if (!parts_.scene || !parts_.world || !parts_.chat || !parts_.checkpoints ||
      (!config_.oracle_perception && (!parts_.renderer || !parts_.perceiver))) {
    throw InputError("the agent needs a scene, a world, a chat model, a checkpoint store and (unless oracle "
                     "perception) a renderer and a perceiver");
  }
  if (config_.mode != AgentMode::kKecra) parts_.memory = nullptr;
  if (config_.queries.empty()) {
    for (const auto& object : parts_.scene->objects()) config_.queries.push_back(object.display_name);
  }
  nodes_ = std::make_unique<Nodes>(parts_, config_, prompts_);
  Nodes* n = nodes_.get();
  const auto bind = [n](NodeResult (Nodes::*fn)(AgentState&, const json*)) {
    return graph::TypedNode<AgentState>([n, fn](AgentState& state, const json* answer) {
      try {
        return (n->*fn)(state, answer);
      } catch (const llm::LlmError& e) {  // a model or embedding call failed for good: the episode ends
        state.llm_error = e.kind();
        return Nodes::Finish(state, EpisodeStatus::kLlmError, e.what());
      }
    });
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

graph::RunOutcome KecraAgent::Start(const std::string& thread_id, const std::string& instruction) {
  if (Trim(instruction).empty()) {
    throw InputError("the instruction is empty; say what the arms should do, e.g. \"put the red cube on the blue cube\"");
  }
  // The instruction must name something the camera sees; nothing is run or stored otherwise.
  const perception::PerceptionResult seen = nodes_->See();
  const std::vector<std::string> words = Words(instruction);
  std::vector<std::string> in_view;
  bool named = false;
  for (const auto& object : seen.objects) {
    in_view.push_back(object.name);
    named = named || Names(words, object.name);
  }
  if (!named) {
    throw InputError("the instruction \"" + instruction + "\" names no object in view (in view: " +
                     (in_view.empty() ? std::string("nothing") : Join(in_view)) + ")");
  }
  AgentState state;
  state.mode = config_.mode;
  state.instruction = instruction;
  state.environment = perception::DescribeEnvironment(*parts_.scene, seen);
  state.environments.push_back(state.environment);
  return Settle(runner_->Start(thread_id, state));
}

graph::RunOutcome KecraAgent::Answer(const std::string& thread_id, const OperatorAnswer& answer) {
  return Settle(runner_->Resume(thread_id, AnswerJson(answer)));
}

graph::RunOutcome KecraAgent::Rewind(std::int64_t checkpoint_id, const std::optional<OperatorAnswer>& answer) {
  if (!answer) return Settle(runner_->ResumeFrom(checkpoint_id, nullptr));
  const json value = AnswerJson(*answer);
  return Settle(runner_->ResumeFrom(checkpoint_id, &value));
}

graph::RunOutcome KecraAgent::Continue(const std::string& thread_id) { return Settle(runner_->Continue(thread_id)); }

graph::RunOutcome KecraAgent::Settle(graph::RunOutcome outcome) {
  if (!parts_.memory || outcome.status == graph::RunStatus::kInterrupted) return outcome;
  try {
    parts_.memory->Remember(outcome.thread_id, outcome.state.get<AgentState>());
  } catch (const Error& e) {  // the episode stands (it is checkpointed); only its memory is lost
    Log().error("long-term memory could not store the episode of thread '{}': {}", outcome.thread_id, e.what());
  }
  return outcome;
}

CheckpointReview ReviewAt(const std::string& thread_id, std::int64_t checkpoint_id, const json& state_json,
                          const json& interrupt) {
  const AgentState state = state_json.get<AgentState>();
  const std::string where = interrupt.is_object() ? interrupt.value("checkpoint", "") : "";
  if (where != kConfirmTasks && where != kConfirmPoses) {
    throw InputError("checkpoint " + std::to_string(checkpoint_id) + " of thread '" + thread_id +
                     "' does not wait at " + kConfirmTasks + " or " + kConfirmPoses + " (its interrupt is " +
                     interrupt.dump() + ")");
  }
  CheckpointReview review;
  if (interrupt.contains("message") && interrupt["message"].is_string()) review.message = interrupt["message"];
  if (where == kConfirmTasks) {
    dialogue::TaskReview& tasks = review.task_review;
    tasks.instruction = state.instruction;
    tasks.environment = state.environment;
    tasks.tasks = state.tasks;
    tasks.round = state.task_round;
    tasks.thread_id = thread_id;
    tasks.checkpoint_id = checkpoint_id;
    return review;
  }
  review.kind = CheckpointReview::Kind::kPoses;
  dialogue::PoseReview& poses = review.pose_review;
  poses.instruction = state.instruction;
  poses.tasks = state.tasks;
  if (!state.executions.empty()) {
    poses.poses = state.executions.back().poses;
    poses.execution = state.executions.back().report;
  }
  poses.round = state.pose_round;
  poses.thread_id = thread_id;
  poses.checkpoint_id = checkpoint_id;
  return review;
}

OperatorAnswer KecraAgent::Ask(const graph::RunOutcome& outcome, dialogue::Operator& op) {
  CheckpointReview review = ReviewAt(outcome.thread_id, outcome.checkpoint_id, outcome.state, outcome.interrupt);
  if (!review.message.empty()) op.Notify(review.message);
  if (review.kind == CheckpointReview::Kind::kTasks) {
    review.task_review.world = parts_.world;
    review.task_review.image = nodes_->Snapshot(outcome.thread_id, std::string(kConfirmTasks) + "_" +
                                                                       std::to_string(review.task_review.round));
    return op.ReviewTasks(review.task_review);
  }
  review.pose_review.world = parts_.world;
  review.pose_review.image = nodes_->Snapshot(outcome.thread_id, std::string(kConfirmPoses) + "_" +
                                                                     std::to_string(review.pose_review.round));
  return op.ReviewPoses(review.pose_review);
}

EpisodeResult KecraAgent::ResultOf(const graph::RunOutcome& outcome) const {
  EpisodeResult result;
  result.thread_id = outcome.thread_id;
  result.checkpoint_id = outcome.checkpoint_id;
  result.state = outcome.state.get<AgentState>();
  result.steps = result.state.steps;
  result.fixes = result.state.fixes;
  result.llm_calls = static_cast<int>(result.state.llm_calls.size());
  if (outcome.status == graph::RunStatus::kStepCap) {
    result.status = EpisodeStatus::kStepCap;
    result.detail = "the engine's node cap was reached";
  } else if (result.state.status) {
    result.status = *result.state.status;
    result.detail = result.state.detail;
  } else {
    result.status = EpisodeStatus::kInvalidOutput;
    result.detail = "the episode stopped at '" + outcome.node + "' without a final status";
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

EpisodeResult KecraAgent::Drive(graph::RunOutcome outcome, dialogue::Operator& op, std::int64_t rewinding) {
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

EpisodeResult KecraAgent::RunEpisode(const std::string& thread_id, const std::string& instruction, dialogue::Operator& op) {
  return Drive(Start(thread_id, instruction), op);
}

EpisodeResult KecraAgent::RewindTo(std::int64_t checkpoint_id, dialogue::Operator& op) {
  const graph::Checkpoint checkpoint = parts_.checkpoints->Get(checkpoint_id);
  if (checkpoint.info.status != graph::CheckpointStatus::kInterrupted) return Drive(Rewind(checkpoint_id, std::nullopt), op);
  // The operator answers the checkpoint again, seeing the world as it was then.
  return Drive(AsItWas(checkpoint_id), op, checkpoint_id);
}

EpisodeResult KecraAgent::ResumeThread(const std::string& thread_id, dialogue::Operator& op) {
  return Drive(Continue(thread_id), op);
}

}  // namespace kecra::agent
