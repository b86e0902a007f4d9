// libFuzzer target: rows read back from the checkpoint store and the results database, as any
// JSON: an agent state (a checkpoint) and a trial record. A record this build cannot read is a
// kecra::Error naming the field; nothing else may escape or crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "kecra/agent/state.hpp"
#include "kecra/core/error.hpp"
#include "kecra/harness/trial_result.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json json = nlohmann::json::parse(std::string(reinterpret_cast<const char*>(data), size), nullptr, false);
  if (json.is_discarded()) return 0;
  try {
    (void)json.get<kecra::agent::AgentState>();
  } catch (const kecra::Error&) {
  }
  try {
    (void)json.get<kecra::harness::TrialResult>();
  } catch (const kecra::Error&) {
  }
  return 0;
}
