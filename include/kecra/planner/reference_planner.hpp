// The reference planner: the default, offline chat backend (`--llm reference`). A deterministic,
// seeded symbolic language planner that reads the rendered prompt text, exactly what a real
// model receives, and answers with the JSON a real model should write ({"tasks": [...]} for Plan
// Tasks, {"poses": [...]} for Generate Poses, Pose Fix and the prompt-only baseline). It sees
// nothing but the request: no scenario, goal or simulator. Limits: docs/reference-planner.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "kecra/llm/chat_model.hpp"
#include "kecra/planner/lexicon.hpp"

namespace kecra::planner {

struct ReferencePlannerOptions {
  std::uint64_t seed = 0;            // used when ChatRequest::seed is unset
  std::filesystem::path lexicon;     // empty: DefaultLexiconPath()
  double reach = 0.9;                // m from the shoulder an arm is planned to reach
  double side_offset = 0.09;         // m between centres for left_of/right_of/in_front_of/behind
  double example_similarity = 0.5;   // masked-word Jaccard above which an example counts as similar
};

// The answering model's name in every ChatResponse.
inline constexpr const char* kReferencePlannerModel = "reference-planner-v1";

class ReferencePlanner final : public llm::ChatModel {
 public:
  // Loads the lexicon (throws InputError naming the file and key).
  explicit ReferencePlanner(ReferencePlannerOptions options = {});

  // Answers a Plan Tasks, re-ask, Generate Poses, Pose Fix or prompt-only request. The same
  // request gives byte-identical text. Throws InputError for an invalid request and LlmError
  // (malformed_response) only when the prompt names no instruction at all.
  llm::ChatResponse Complete(const llm::ChatRequest& request) override;
  // "reference-planner-v1(seed 7, lexicon v1)".
  std::string Describe() const override;

  // The answer text alone (what Complete returns as text).
  std::string Answer(const llm::ChatRequest& request) const;

 private:
  ReferencePlannerOptions options_;
  Lexicon lexicon_;
};

// The reference planner with its default lexicon and `seed`.
std::unique_ptr<llm::ChatModel> MakeReferencePlanner(std::uint64_t seed);

}  // namespace kecra::planner
