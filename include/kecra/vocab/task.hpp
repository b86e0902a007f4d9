// The structured sub-task list that Plan Tasks answers with (whichever model wrote it), its
// strict parsing and its JSON codec. Structure is what lets an operator, scripted or human,
// check a plan.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/vocab/arm.hpp"
#include "kecra/vocab/relation.hpp"

namespace kecra::vocab {

// What a sub-task does.
enum class Action {
  kPick,      // grasp `object` with `arm` (from above)
  kPlace,     // put the held `object` down, `relation` `reference` (e.g. on_top blue cube)
  kHandover,  // `arm` passes the held `object` to the other arm in the handover zone
  kMove,      // pick and place in one sub-task
  kRelease,   // open `arm`'s gripper
  kReady,     // `arm` returns to the ready pose
};

inline constexpr EnumName<Action> kActionNames[] = {{Action::kPick, "pick"},   {Action::kPlace, "place"},
                                                    {Action::kHandover, "handover"}, {Action::kMove, "move"},
                                                    {Action::kRelease, "release"},   {Action::kReady, "ready"}};
static_assert(IsCompleteTable(kActionNames));

// "pick", "place", "handover", "move", "release" or "ready".
constexpr const char* ActionName(Action action) { return NameOf(kActionNames, action); }
// Parses an action name; nullopt if unknown.
constexpr std::optional<Action> ParseAction(std::string_view name) { return ValueOf(kActionNames, name); }

struct SubTask {
  Action action = Action::kPick;
  std::string object;                  // display name, e.g. "red cube" (empty for ready/release)
  Arm arm = Arm::kRight;
  std::optional<Relation> relation;    // place, move
  std::optional<std::string> reference;  // the reference object's display name (place, move)
  std::string description;             // free text for people

  bool operator==(const SubTask& other) const;
};

// {"action": .., "object": .., "arm": .., ["relation": .., "reference": ..,] "description": ..}.
void to_json(nlohmann::json& j, const SubTask& task);
// The inverse of to_json; throws nlohmann::json::exception or InputError on a malformed task
// (use ParseTaskList for a model's answer).
void from_json(const nlohmann::json& j, SubTask& task);

// The result of reading a Plan Tasks answer: the tasks, or why the answer is not acceptable.
struct TaskListParse {
  std::vector<SubTask> tasks;
  std::vector<std::string> errors;  // each names the task index and the field
  bool ok() const { return errors.empty(); }
};

// The most sub-tasks one answer may list (docs/limits.md): a Table 1 plan needs at most about 12.
inline constexpr std::size_t kMaxSubTasks = 64;

// Parses `{"tasks": [...]}` (or a bare array) strictly (at most kMaxSubTasks tasks): JSON object fields of every task checked
// (action known, object and arm present, arm left/right, relation known, no unknown keys).
// Text around one JSON object (a model's prose or a ```json fence) is tolerated. Never throws.
TaskListParse ParseTaskList(std::string_view answer);

// The task list as the JSON text shown in later prompts and to operators: {"tasks": [...]}.
std::string FormatTaskList(const std::vector<SubTask>& tasks);
// One line per task for people: "1. pick red cube with the right arm - pick up the red cube".
std::string DescribeTaskList(const std::vector<SubTask>& tasks);

// The first JSON object or array in a model's answer (skipping prose and code fences), or nullopt.
std::optional<nlohmann::json> ExtractJson(std::string_view answer);

}  // namespace kecra::vocab
