#include "kecra/agent/episode.hpp"

#include "kecra/core/error.hpp"

namespace kecra::agent {

const char* EpisodeStatusName(EpisodeStatus status) { return NameOf(kEpisodeStatusNames, status); }

std::optional<EpisodeStatus> ParseEpisodeStatus(std::string_view name) { return ValueOf(kEpisodeStatusNames, name); }

const char* AgentModeName(AgentMode mode) { return NameOf(kAgentModeNames, mode); }

AgentMode ParseAgentMode(std::string_view name) {
  if (const auto mode = ValueOf(kAgentModeNames, name)) return *mode;
  throw InputError("unknown agent mode '" + std::string(name) + "'; use " + NameList(kAgentModeNames));
}

}  // namespace kecra::agent
