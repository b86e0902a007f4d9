// Reading a rendered prompt the way the reference planner does: which node asked (from the
// `## Section` headers of the user messages), the environment lines, the instruction, operator
// feedback, retrieved examples (or demonstrations), approved tasks, and the problems of earlier
// answers (re-ask and pose-fix turns).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kecra/llm/chat_model.hpp"

namespace kecra::planner {

// A point in metres, in the right arm's base frame unless named otherwise.
struct Point {
  double x = 0.0, y = 0.0, z = 0.0;
};

// The right arm's base frame is 1.0 m to the right (-y) of the left arm's: y_left = y_right - 1.0.
inline constexpr double kBaseSeparation = 1.0;  // m

// One environment line: "- The red cube is ... its centre is at (...) m in the left arm's base
// frame and at (...) m in the right arm's base frame." or "- The yellow cube was not found."
struct EnvObject {
  std::string name;        // "red cube"
  bool found = false;
  Point size;              // long (x), wide (y), high (z), m
  Point centre;            // centre in the right arm's base frame, m
};

// A retrieved example or demonstration, in the format of docs/reference-planner.md:
// lines "Instruction: ...", "Before: {json}", "Feedback: ...", "Tasks: {json}", "Poses: {json}".
struct PromptExample {
  std::string instruction;
  std::vector<std::string> feedback;
  // A past correction's list before the feedback (tasks or poses), or empty. Read so that its
  // (possibly multi-line) JSON is not taken for other keys; the planner learns from the list after.
  std::string before_json;
  std::string tasks_json;  // {"tasks": [...]} or empty (after a correction: the list it led to)
  std::string poses_json;  // {"poses": [...]} or empty
};

// Which answer the prompt asks for.
enum class PromptKind { kPlanTasks, kGeneratePoses, kPromptOnly, kUnknown };

struct PromptView {
  PromptKind kind = PromptKind::kUnknown;
  std::string environment_header;  // "Environment (perception: rendered RGB-D):" (may be empty)
  std::vector<EnvObject> objects;  // in the order of the environment lines
  std::string instruction;
  std::vector<std::string> feedback;  // operator feedback lines, oldest first ("None" dropped)
  std::vector<PromptExample> examples;  // retrieved examples or demonstrations
  std::string approved_tasks;  // Generate Poses: the "## Approved tasks" text
  std::string previous_tasks;  // Plan Tasks: the "## Previous plan" the operator rejected (empty: none)
  // One entry per re-ask / fix turn after the first user message, oldest first: the problem lines.
  std::vector<std::vector<std::string>> fix_rounds;
  // The content the seeded choices depend on: environment, examples (or demonstrations), feedback
  // and instruction, not the template around them, so that the same content gives the same
  // choices whichever node asked.
  std::string content_text;

  // The object named `name` (exact), or nullptr.
  const EnvObject* Find(std::string_view name) const;
};

// Reads a chat request. Never throws on odd text: what cannot be read stays empty.
PromptView ReadPrompt(const llm::ChatRequest& request);

// Parses one environment line; nullopt if the line is not one.
std::optional<EnvObject> ParseEnvironmentLine(std::string_view line);

// Parses the examples section; blocks start at a line "Example ..." or "Instruction: ...".
std::vector<PromptExample> ParseExamples(std::string_view text);

}  // namespace kecra::planner
