// How an episode ended as the agent knows it, and the agent's modes. The agent does not know the
// benchmark's goal: whether an approved episode met it is judged by the trial harness
// (harness/trial.hpp) on the physics state afterwards.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "kecra/core/enum_names.hpp"

namespace kecra::agent {

// How an episode ended (closed set).
enum class EpisodeStatus {
  kApproved,         // the operator approved the executed result
  kExecuted,         // prompt-only: the poses ran and nobody reviews them
  kStepCap,          // the step cap was reached
  kInvalidOutput,    // the model's output stayed unusable after the capped fixes or re-asks
  kLlmError,         // the model could not be called (unreachable, auth, truncated, ...)
  kSimulationError,  // the physics went unstable during execution
};
inline constexpr EnumName<EpisodeStatus> kEpisodeStatusNames[] = {
    {EpisodeStatus::kApproved, "approved"},         {EpisodeStatus::kExecuted, "executed"},
    {EpisodeStatus::kStepCap, "step_cap"},          {EpisodeStatus::kInvalidOutput, "invalid_output"},
    {EpisodeStatus::kLlmError, "llm_error"},        {EpisodeStatus::kSimulationError, "simulation_error"}};
static_assert(IsCompleteTable(kEpisodeStatusNames));

// "approved", "executed", "step_cap", "invalid_output", "llm_error", "simulation_error".
const char* EpisodeStatusName(EpisodeStatus status);
// Parses the names above; nullopt otherwise.
std::optional<EpisodeStatus> ParseEpisodeStatus(std::string_view name);

// The agent's modes (paper, §4.1).
enum class AgentMode {
  kKecra,       // the full graph with knowledge-graph retrieval
  kNoKg,        // the same graph without retrieval
  kPromptOnly,  // one call from instruction + environment + demonstrations to poses, executed once
};
inline constexpr EnumName<AgentMode> kAgentModeNames[] = {
    {AgentMode::kKecra, "kecra"}, {AgentMode::kNoKg, "no-kg"}, {AgentMode::kPromptOnly, "prompt-only"}};
static_assert(IsCompleteTable(kAgentModeNames));

// "kecra", "no-kg", "prompt-only".
const char* AgentModeName(AgentMode mode);
// Parses the names above; throws InputError naming the text otherwise.
AgentMode ParseAgentMode(std::string_view name);

}  // namespace kecra::agent
