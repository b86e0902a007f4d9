#include "kecra/harness/trial.hpp"

#include <chrono>
#include <exception>

#include "kecra/core/error.hpp"
#include "kecra/core/stage_clock.hpp"
#include "kecra/core/text.hpp"
#include "kecra/operators/scripted_operator.hpp"

namespace kecra::harness {
namespace {

// Records every review and answer as dialogue turns, then forwards to the operator it wraps.
class DialogueRecorder final : public dialogue::Operator {
 public:
  DialogueRecorder(dialogue::Operator& inner, Cell& cell, TrialResult& result, const std::function<void(const DialogueTurn&)>& on_turn)
      : inner_(inner), cell_(cell), result_(result), on_turn_(on_turn) {}

  void Say(std::string speaker, std::string text) {
    result_.dialogue.push_back({std::move(speaker), std::move(text)});
    if (on_turn_) on_turn_(result_.dialogue.back());
  }
  dialogue::OperatorAnswer ReviewTasks(const dialogue::TaskReview& review) override {
    Say("assistant", "proposed sub-tasks (round " + std::to_string(review.round) + "):\n" +
                         Trim(vocab::DescribeTaskList(review.tasks)));
    return Answered(inner_.ReviewTasks(review));
  }
  dialogue::OperatorAnswer ReviewPoses(const dialogue::PoseReview& review) override {
    cell_.ObserveSteps();  // the world as it came to rest after the execution
    Say("assistant", "executed " + std::to_string(review.poses.size()) + " poses (round " + std::to_string(review.round) + ")");
    for (const auto& event : review.execution.events) Say("world", event.text);
    return Answered(inner_.ReviewPoses(review));
  }
  std::string Describe() const override { return inner_.Describe(); }

 private:
  dialogue::OperatorAnswer Answered(dialogue::OperatorAnswer answer) {
    Say("operator", answer.approved ? "approve" : answer.correction);
    return answer;
  }
  dialogue::Operator& inner_;
  Cell& cell_;
  TrialResult& result_;
  const std::function<void(const DialogueTurn&)>& on_turn_;
};

TrialStatus StatusOf(agent::EpisodeStatus status, bool goal_holds) {
  switch (status) {
    case agent::EpisodeStatus::kApproved:
    case agent::EpisodeStatus::kExecuted: return goal_holds ? TrialStatus::kSuccess : TrialStatus::kGoalNotMet;
    case agent::EpisodeStatus::kStepCap: return TrialStatus::kStepCap;
    case agent::EpisodeStatus::kInvalidOutput: return TrialStatus::kInvalidOutput;
    case agent::EpisodeStatus::kLlmError: return TrialStatus::kLlmError;
    case agent::EpisodeStatus::kSimulationError: return TrialStatus::kSimulationError;
  }
  return TrialStatus::kCrash;
}

// Every verdict's reason, in goal order.
std::string DetailOf(const std::vector<GoalVerdict>& verdicts) {
  std::vector<std::string> reasons;
  for (const auto& verdict : verdicts) reasons.push_back(verdict.reason);
  return Join(reasons, "; ");
}

}  // namespace

std::string TrialThread(graph::Checkpointer& checkpoints, const TrialRequest& request) {
  const std::string& label = request.spec.label;
  if (!checkpoints.HasThread(label) || request.existing == ExistingThread::kResume) return label;
  if (request.existing == ExistingThread::kRefuse) {
    const graph::CheckpointInfo last = checkpoints.Latest(label).info;
    throw InputError("trial '" + label + "' already has a thread in " + checkpoints.path().string() + " (last checkpoint " +
                     std::to_string(last.checkpoint_id) + ": " + last.node + ", " + graph::CheckpointStatusName(last.status) +
                     ")");
  }
  for (int n = 2;; ++n) {
    const std::string thread = label + "#" + std::to_string(n);
    if (!checkpoints.HasThread(thread)) return thread;
  }
}

Judgement JudgeEpisode(Cell& cell, const agent::EpisodeResult& episode) {
  Judgement judgement;
  judgement.verdicts = cell.Judge();
  judgement.status = StatusOf(episode.status, GoalHolds(judgement.verdicts));
  const bool ended = episode.status == agent::EpisodeStatus::kApproved || episode.status == agent::EpisodeStatus::kExecuted;
  judgement.detail = ended ? DetailOf(judgement.verdicts) : episode.detail;
  return judgement;
}

TrialResult RunTrial(Workbench& bench, const TrialRequest& request, const CellOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const StageSeconds stages_before = ThreadStageSeconds();
  const scenario::TrialSpec& spec = request.spec;
  if (spec.scenario == nullptr) throw InputError("RunTrial: the trial spec names no scenario");
  TrialResult result;
  result.label = spec.label;
  result.thread_id = TrialThread(bench.checkpoints(), request);
  result.scenario = spec.scenario->name;
  result.category = spec.scenario->category ? scenario::CategoryName(*spec.scenario->category) : "";
  result.trial_index = spec.trial_index;
  result.variant = spec.variant;
  result.layout_seed = spec.layout_seed;
  result.instruction = spec.instruction;
  result.mode = agent::AgentModeName(options.mode);
  result.model = bench.chat().model_description();
  result.against_convention = spec.scenario->preferences.against_convention;
  try {
    Cell cell(bench, *spec.scenario, spec.layout_seed, options);
    operators::ScriptedOperator scripted(bench.scene(), *spec.scenario, request.operator_seed);
    result.operator_description = scripted.Describe();
    result.perception = cell.CheckPerception();
    DialogueRecorder op(scripted, cell, result, request.on_turn);
    const bool resume = bench.checkpoints().HasThread(result.thread_id);
    if (!resume) op.Say("operator", spec.instruction);
    const agent::EpisodeResult episode = resume ? cell.agent().ResumeThread(result.thread_id, op)
                                                : cell.agent().RunEpisode(result.thread_id, spec.instruction, op);
    result.episode = episode.state;  // kept even when judging throws (memory has remembered it)
    Judgement judgement = JudgeEpisode(cell, episode);
    result.status = judgement.status;
    result.detail = std::move(judgement.detail);
    result.verdicts = std::move(judgement.verdicts);
    result.episode_status = agent::EpisodeStatusName(episode.status);
    result.steps = episode.steps;
    result.fixes = episode.fixes;
    result.llm_calls = episode.llm_calls;
    result.retrievals = episode.state.retrievals;
    for (const auto& call : episode.state.llm_calls) {
      result.prompt_tokens += call.prompt_tokens;
      result.completion_tokens += call.completion_tokens;
      result.timings.llm_s += call.latency_s;
    }
    for (const auto& execution : episode.state.executions) {
      result.timings.execution_wall_s += execution.report.wall_seconds;
      result.timings.sim_s += execution.report.sim_seconds;
    }
  } catch (const std::exception& e) {
    result.status = TrialStatus::kCrash;
    result.detail = e.what();
  } catch (...) {
    result.status = TrialStatus::kCrash;
    result.detail = "an exception that is not a std::exception";
  }
  const StageSeconds stages = ThreadStageSeconds() - stages_before;
  result.timings.physics_s = stages[Stage::kPhysics];
  result.timings.rendering_s = stages[Stage::kRendering];
  result.timings.perception_s = stages[Stage::kPerception];
  result.timings.planner_s = stages[Stage::kPlanner];
  result.timings.memory_s = stages[Stage::kMemory];
  result.timings.database_s = stages[Stage::kDatabase];
  result.timings.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace kecra::harness
