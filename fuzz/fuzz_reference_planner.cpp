// libFuzzer target: the offline reference planner over arbitrary prompt text. The first byte
// picks the system prompt (Plan Tasks, Generate Poses, prompt-only) the agent would send; the rest
// is the user message (instruction, environment, examples, feedback, as any bytes). The planner
// answers or throws kecra::Error; it never crashes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/planner/prompt.hpp"
#include "kecra/planner/reference_planner.hpp"

namespace {

const std::string& SystemPrompt(std::uint8_t choice) {
  static const std::string prompts[] = {
      kecra::ReadInputFile(kecra::AssetPath("prompts/plan_tasks.system.txt"), "prompt"),
      kecra::ReadInputFile(kecra::AssetPath("prompts/generate_poses.system.txt"), "prompt"),
      kecra::ReadInputFile(kecra::AssetPath("prompts/prompt_only.system.txt"), "prompt"),
  };
  return prompts[choice % 3];
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static kecra::planner::ReferencePlanner planner;
  const std::string user(reinterpret_cast<const char*>(data + 1), size - 1);
  kecra::llm::ChatRequest request;
  request.model = "reference";
  request.messages = {{kecra::llm::Role::kSystem, SystemPrompt(data[0])}, {kecra::llm::Role::kUser, user}};
  try {
    (void)planner.Complete(request);
  } catch (const kecra::Error&) {
  }
  (void)kecra::planner::ParseExamples(user);
  return 0;
}
