// What an episode leaves behind: the closed status, the paper's step count, the fix count, and a
// record of every node visit, LLM call, operator answer, validation error and execution.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace kecra::agent {

// How an episode ended (OMPL-style closed status).
enum class EpisodeStatus {
  kSuccess,          // the operator approved and the goal holds (or there is no goal to check)
  kGoalNotMet,       // the run ended but the goal's predicates do not hold
  kStepCap,          // the scenario's step cap was reached
  kInvalidOutput,    // the model's output stayed unusable after the capped fixes or re-asks
  kLlmError,         // the model could not be called (unreachable, auth, truncated, ...)
  kSimulationError,  // the physics went unstable during execution
};

// "success", "goal_not_met", "step_cap", "invalid_output", "llm_error", "simulation_error".
const char* EpisodeStatusName(EpisodeStatus status);
// Parses the names above; nullopt otherwise.
std::optional<EpisodeStatus> ParseEpisodeStatus(std::string_view name);

// The agent's modes (paper, §4.1).
enum class AgentMode {
  kKecra,       // the full graph with knowledge-graph retrieval
  kNoKg,        // the same graph without retrieval
  kPromptOnly,  // one call from instruction + environment + demonstrations to poses, executed once
};

// "kecra", "no-kg", "prompt-only".
const char* AgentModeName(AgentMode mode);
// Parses the names above; throws InputError naming the text otherwise.
AgentMode ParseAgentMode(std::string_view name);

// The outcome of one episode.
struct EpisodeResult {
  std::string thread_id;
  EpisodeStatus status = EpisodeStatus::kGoalNotMet;
  std::string detail;  // why, in words (the failing predicate, the LLM error, ...)
  int steps = 0;       // Plan Tasks, Confirm Tasks, Generate Poses, Confirm Poses visits (paper §4.1)
  int fixes = 0;       // Pose Fix calls (no human involved)
  int llm_calls = 0;
  nlohmann::json record;  // node_visits, llm_calls, operator_answers, validation_errors, executions
};

}  // namespace kecra::agent
