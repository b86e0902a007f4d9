#include "kecra/agent/episode.hpp"

#include "kecra/core/error.hpp"

namespace kecra::agent {
namespace {

constexpr const char* kStatusNames[] = {"success", "goal_not_met", "step_cap", "invalid_output", "llm_error",
                                        "simulation_error"};

}  // namespace

const char* EpisodeStatusName(EpisodeStatus status) { return kStatusNames[static_cast<int>(status)]; }

std::optional<EpisodeStatus> ParseEpisodeStatus(std::string_view name) {
  for (int i = 0; i < 6; ++i) {
    if (name == kStatusNames[i]) return static_cast<EpisodeStatus>(i);
  }
  return std::nullopt;
}

const char* AgentModeName(AgentMode mode) {
  switch (mode) {
    case AgentMode::kKecra: return "kecra";
    case AgentMode::kNoKg: return "no-kg";
    case AgentMode::kPromptOnly: return "prompt-only";
  }
  return "unknown";
}

AgentMode ParseAgentMode(std::string_view name) {
  if (name == "kecra") return AgentMode::kKecra;
  if (name == "no-kg") return AgentMode::kNoKg;
  if (name == "prompt-only") return AgentMode::kPromptOnly;
  throw InputError("unknown agent mode '" + std::string(name) + "'; use kecra, no-kg or prompt-only");
}

}  // namespace kecra::agent
