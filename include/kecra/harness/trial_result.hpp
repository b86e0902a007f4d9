// What one benchmark trial leaves behind: a typed record with a closed status (OMPL Benchmark's
// run record, with crash), judged by the harness from the physics state after the episode ended.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/agent/state.hpp"
#include "kecra/core/enum_names.hpp"

namespace kecra::harness {

// How a trial ended (closed set).
enum class TrialStatus {
  kSuccess,          // the episode ended (approved, or executed in prompt-only) and the goal holds
  kGoalNotMet,       // the episode ended but the goal's predicates do not hold
  kStepCap,          // the step cap was reached
  kInvalidOutput,    // the model's output stayed unusable after the capped fixes or re-asks
  kLlmError,         // the model could not be called
  kSimulationError,  // the physics went unstable
  kCrash,            // the trial threw (a bug or a broken part); the suite goes on
};
inline constexpr EnumName<TrialStatus> kTrialStatusNames[] = {
    {TrialStatus::kSuccess, "success"},          {TrialStatus::kGoalNotMet, "goal_not_met"},
    {TrialStatus::kStepCap, "step_cap"},         {TrialStatus::kInvalidOutput, "invalid_output"},
    {TrialStatus::kLlmError, "llm_error"},       {TrialStatus::kSimulationError, "simulation_error"},
    {TrialStatus::kCrash, "crash"}};
static_assert(IsCompleteTable(kTrialStatusNames));

// "success", "goal_not_met", "step_cap", "invalid_output", "llm_error", "simulation_error", "crash".
const char* TrialStatusName(TrialStatus status);
// Parses the names above; nullopt otherwise.
std::optional<TrialStatus> ParseTrialStatus(const std::string& name);

// One goal predicate judged on the final physics state.
struct GoalVerdict {
  std::string predicate;  // e.g. "red cube on top of blue cube (tolerance 1.5 cm)"
  bool holds = false;
  std::string reason;     // the measured numbers, e.g. "red cube is 0.4 cm from blue cube's top centre, ..."
};

// What perception made of one queried object in the trial's starting scene, against ground truth.
struct ObjectCheck {
  std::string query;            // e.g. "red cube"
  bool detected = false;        // perception reported an object for it
  bool correct = false;         // within the match radius of the true object
  double position_error_m = 0.0;  // |estimated centre - true centre| (detected and present)
};

// Perception of the starting scene (what the agent's first prompt describes) against ground truth.
struct PerceptionCheck {
  int true_positives = 0;
  int false_positives = 0;
  int false_negatives = 0;
  double mean_position_error_m = 0.0;  // over true positives
  double max_position_error_m = 0.0;
  std::vector<ObjectCheck> objects;    // in query order
};

// One line of the dialogue as the operator saw it.
struct DialogueTurn {
  std::string speaker;  // "operator", "assistant" or "world" (an execution event)
  std::string text;
};

// Where a trial's time went (wall seconds, except sim_s).
struct TrialTimings {
  double total_s = 0.0;           // the whole trial: setup, episode, judging
  double llm_s = 0.0;             // the LLM calls' latency
  double execution_wall_s = 0.0;  // executing poses in physics
  double sim_s = 0.0;             // simulated seconds of execution
  // Exclusive wall time per stage (core/stage_clock.hpp) during the trial: mj_step, rendering,
  // perception on rendered frames, the chat model, long-term memory, the checkpoint store; the
  // rest of total_s is IK, the executor, the operator, setup and judging.
  double physics_s = 0.0;
  double rendering_s = 0.0;
  double perception_s = 0.0;
  double planner_s = 0.0;
  double memory_s = 0.0;
  double database_s = 0.0;
};

struct TrialResult {
  std::string label;        // e.g. "single_arm/sa_01_red_on_blue/v2/t17"
  std::string thread_id;    // the checkpoint thread (the label, or label#N for a restart)
  std::string scenario;     // the family (scenario) name
  std::string category;     // "single_arm", ... or "" for a plain scenario
  int trial_index = 0;
  int variant = 0;
  std::uint64_t layout_seed = 0;
  std::string instruction;
  std::string mode;         // "kecra", "no-kg", "prompt-only"
  std::string model;        // the chat model, as it describes itself (without the cache in front of it)
  std::string operator_description;
  // The family wants a word read against the system prompt's convention (reports count it apart).
  bool against_convention = false;

  TrialStatus status = TrialStatus::kCrash;
  std::string detail;          // why, in words
  std::string episode_status;  // the agent's own account ("approved", ...; empty after a crash)
  int steps = 0;
  int fixes = 0;
  int llm_calls = 0;
  std::int64_t prompt_tokens = 0;
  std::int64_t completion_tokens = 0;
  TrialTimings timings;
  std::vector<GoalVerdict> verdicts;
  PerceptionCheck perception;
  std::vector<DialogueTurn> dialogue;
  // What long-term memory was asked and found (kecra mode only; the episode holds the same).
  std::vector<agent::RetrievalRecord> retrievals;
  // The episode record: the agent's final state (node visits, LLM calls, answers, executions);
  // absent after a crash.
  std::optional<agent::AgentState> episode;
};

void to_json(nlohmann::json& j, const TrialResult& result);
// Throws kecra::Error naming the field for a record that is not a TrialResult.
void from_json(const nlohmann::json& j, TrialResult& result);

}  // namespace kecra::harness
