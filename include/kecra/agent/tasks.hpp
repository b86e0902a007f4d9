// The structured sub-task list that Plan Tasks answers with (whichever model wrote it), and its
// strict parsing. Structure is what lets an operator, scripted or human, check a plan.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace kecra::agent {

// What a sub-task does.
enum class Action {
  kPick,      // grasp `object` with `arm` (from above)
  kPlace,     // put the held `object` down, `relation` `reference` (e.g. on_top blue cube)
  kHandover,  // `arm` passes the held `object` to the other arm in the handover zone
  kMove,      // pick and place in one sub-task
  kRelease,   // open `arm`'s gripper
  kReady,     // `arm` returns to the ready pose
};

// "pick", "place", "handover", "move", "release" or "ready".
const char* ActionName(Action action);
// Parses an action name; nullopt if unknown.
std::optional<Action> ParseAction(std::string_view name);

// The spatial relations a place or move can name. Ambiguous words of an instruction ("beside",
// "next to") must be resolved into one of these by the planner.
inline constexpr const char* kRelations[] = {"on_top", "left_of", "right_of", "in_front_of", "behind", "at"};

struct SubTask {
  Action action = Action::kPick;
  std::string object;                  // display name, e.g. "red cube"
  std::string arm;                     // "left" or "right"
  std::optional<std::string> relation;  // one of kRelations (place, move)
  std::optional<std::string> reference;  // the reference object's display name (place, move)
  std::string description;              // free text for people

  nlohmann::json ToJson() const;
};

// The result of reading a Plan Tasks answer: the tasks, or why the answer is not acceptable.
struct TaskListParse {
  std::vector<SubTask> tasks;
  std::vector<std::string> errors;  // each names the task index and the field
  bool ok() const { return errors.empty(); }
};

// Parses `{"tasks": [...]}` (or a bare array) strictly: JSON object fields of every task checked
// (action known, object and arm present, arm left/right, relation known, no unknown keys).
// Text around one JSON object (a model's prose or a ```json fence) is tolerated. Never throws.
TaskListParse ParseTaskList(std::string_view answer);

// The task list as the JSON text shown in later prompts and to operators: {"tasks": [...]}.
std::string FormatTaskList(const std::vector<SubTask>& tasks);
// One line per task for people: "1. pick red cube with the right arm — pick up the red cube".
std::string DescribeTaskList(const std::vector<SubTask>& tasks);

// The first JSON object or array in a model's answer (skipping prose and code fences), or nullopt.
std::optional<nlohmann::json> ExtractJson(std::string_view answer);

}  // namespace kecra::agent
