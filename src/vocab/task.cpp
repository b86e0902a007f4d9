#include "kecra/vocab/task.hpp"

#include "kecra/vocab/answer.hpp"

#include <algorithm>
#include <sstream>

#include "kecra/core/error.hpp"

namespace kecra::vocab {
namespace {

constexpr const char* kTaskKeys[] = {"action", "object", "arm", "relation", "reference", "description"};

}  // namespace

bool SubTask::operator==(const SubTask& other) const {
  return action == other.action && object == other.object && arm == other.arm && relation == other.relation &&
         reference == other.reference && description == other.description;
}

void to_json(nlohmann::json& j, const SubTask& task) {
  j = {{"action", ActionName(task.action)}, {"object", task.object}, {"arm", ArmName(task.arm)}};
  if (task.relation) j["relation"] = RelationName(*task.relation);
  if (task.reference) j["reference"] = *task.reference;
  j["description"] = task.description;
}

void from_json(const nlohmann::json& j, SubTask& task) {
  const TaskListParse parse = ParseTaskList(nlohmann::json::array({j}).dump());
  if (!parse.ok()) throw InputError("malformed sub-task " + j.dump() + ": " + parse.errors.front());
  task = parse.tasks.front();
}

std::optional<nlohmann::json> ExtractJson(std::string_view answer) {
  for (std::size_t start = 0; start < answer.size(); ++start) {
    if (answer[start] != '{' && answer[start] != '[') continue;
    // Find the matching close bracket, skipping strings, then try to parse that span.
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = start; i < answer.size(); ++i) {
      const char c = answer[i];
      if (in_string) {
        if (c == '\\') ++i;
        else if (c == '"') in_string = false;
        continue;
      }
      if (c == '"') in_string = true;
      else if (c == '{' || c == '[') ++depth;
      else if (c == '}' || c == ']') {
        if (--depth == 0) {
          auto parsed = nlohmann::json::parse(answer.substr(start, i - start + 1), nullptr, false);
          if (!parsed.is_discarded()) return parsed;
          break;
        }
      }
    }
  }
  return std::nullopt;
}

TaskListParse ParseTaskList(std::string_view answer) {
  TaskListParse parse;
  if (const auto too_long = AnswerTooLong(answer)) {
    parse.errors.push_back(*too_long);
    return parse;
  }
  const auto json = ExtractJson(answer);
  if (!json) {
    parse.errors.push_back("the answer contains no JSON object; expected {\"tasks\": [...]}");
    return parse;
  }
  const nlohmann::json* list = &*json;
  if (json->is_object()) {
    if (!json->contains("tasks")) {
      parse.errors.push_back("the JSON object has no \"tasks\" list; expected {\"tasks\": [...]}");
      return parse;
    }
    list = &(*json)["tasks"];
  }
  if (!list->is_array() || list->empty()) {
    parse.errors.push_back("\"tasks\" must be a non-empty list of sub-task objects");
    return parse;
  }
  if (list->size() > kMaxSubTasks) {
    parse.errors.push_back("\"tasks\" lists " + std::to_string(list->size()) + " sub-tasks; at most " + std::to_string(kMaxSubTasks) +
                           " per answer");
    return parse;
  }
  for (std::size_t i = 0; i < list->size(); ++i) {
    const nlohmann::json& item = (*list)[i];
    const std::string label = "task " + std::to_string(i + 1);
    if (!item.is_object()) {
      parse.errors.push_back(label + " is not a JSON object");
      continue;
    }
    for (const auto& entry : item.items()) {
      const std::string& key = entry.key();  // not a structured binding: lambdas cannot capture those in C++17
      if (std::none_of(std::begin(kTaskKeys), std::end(kTaskKeys), [&](const char* k) { return key == k; })) {
        parse.errors.push_back(label + " has an unknown field \"" + key + "\"");
      }
    }
    const auto text = [&](const char* key) -> std::optional<std::string> {
      if (!item.contains(key) || item[key].is_null()) return std::nullopt;
      if (!item[key].is_string()) {
        parse.errors.push_back(label + ": \"" + key + "\" must be a string");
        return std::nullopt;
      }
      return item[key].get<std::string>();
    };
    SubTask task;
    const auto action = text("action");
    const auto parsed_action = action ? ParseAction(*action) : std::nullopt;
    if (!parsed_action) {
      parse.errors.push_back(label + ": \"action\" must be one of " + NameList(kActionNames, ", ") +
                             (action ? ", got \"" + *action + "\"" : std::string(", and is missing")));
      continue;
    }
    task.action = *parsed_action;
    task.object = text("object").value_or("");
    const std::string arm = text("arm").value_or("");
    const std::optional<std::string> relation = text("relation");
    task.reference = text("reference");
    task.description = text("description").value_or("");
    if (task.object.empty() && task.action != Action::kReady && task.action != Action::kRelease) {
      parse.errors.push_back(label + ": \"object\" is missing");
    }
    if (const auto parsed_arm = ParseArm(arm)) {
      task.arm = *parsed_arm;
    } else {
      parse.errors.push_back(label + ": \"arm\" must be \"left\" or \"right\", got \"" + arm + "\"");
    }
    if (relation) {
      task.relation = ParseRelation(*relation);
      if (!task.relation) {
        parse.errors.push_back(label + ": unknown relation \"" + *relation + "\"; use " + NameList(kRelationNames));
      }
    }
    if ((task.action == Action::kPlace || task.action == Action::kMove) && (!relation || !task.reference)) {
      parse.errors.push_back(label + ": a " + std::string(ActionName(task.action)) + " needs \"relation\" and \"reference\"");
    }
    parse.tasks.push_back(std::move(task));
  }
  return parse;
}

std::string FormatTaskList(const std::vector<SubTask>& tasks) {
  return nlohmann::json{{"tasks", tasks}}.dump();
}

std::string DescribeTaskList(const std::vector<SubTask>& tasks) {
  std::ostringstream out;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const SubTask& t = tasks[i];
    out << i + 1 << ". " << ActionName(t.action) << " " << t.object;
    if (t.relation) out << " " << RelationName(*t.relation) << (t.reference ? " " + *t.reference : "");
    out << " with the " << ArmName(t.arm) << " arm";
    if (!t.description.empty()) out << " - " << t.description;
    out << "\n";
  }
  return out.str();
}

}  // namespace kecra::vocab
