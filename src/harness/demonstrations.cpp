#include "kecra/harness/demonstrations.hpp"

#include <fstream>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/core/text.hpp"

namespace kecra::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::size_t kMaxDemonstrations = 10000;

json ToJson(const Demonstration& d) {
  return {{"category", d.category}, {"family", d.family},           {"source", d.source}, {"instruction", d.instruction},
          {"feedback", d.feedback}, {"tasks", d.tasks},             {"environment", d.environment},
          {"poses", d.poses}};
}

Demonstration FromJson(const json& j) {
  Demonstration d;
  d.category = j.at("category").get<std::string>();
  d.family = j.at("family").get<std::string>();
  d.source = j.value("source", "");
  d.instruction = j.at("instruction").get<std::string>();
  d.feedback = j.at("feedback").get<std::vector<std::string>>();
  d.tasks = j.at("tasks").get<std::vector<vocab::SubTask>>();
  d.environment = j.at("environment").get<std::string>();
  d.poses = j.at("poses").get<std::vector<vocab::Pose>>();
  return d;
}

}  // namespace

std::optional<Demonstration> DemonstrationOf(const TrialResult& trial) {
  if (trial.mode != "kecra" || trial.status != TrialStatus::kSuccess || !trial.episode) return std::nullopt;
  const agent::AgentState& state = *trial.episode;
  if (state.executions.size() != 1 || state.environments.empty()) return std::nullopt;
  Demonstration d;
  d.category = trial.category;
  d.family = trial.scenario;
  d.source = trial.label;
  d.instruction = state.instruction;
  d.feedback = state.task_feedback;
  d.feedback.insert(d.feedback.end(), state.pose_feedback.begin(), state.pose_feedback.end());
  d.tasks = state.tasks;
  d.environment = state.environments[0];  // pose round 0 planned from the starting scene
  d.poses = state.executions[0].poses;
  return d;
}

DemonstrationSet LoadDemonstrations(const fs::path& path) {
  std::ifstream in(path);
  if (!in || fs::is_directory(path)) throw InputError("cannot read the demonstrations file '" + path.string() + "'");
  json root;
  try {
    root = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError("demonstrations file '" + path.string() + "' is not JSON: " + e.what());
  }
  if (!root.is_object() || !root.contains("demonstrations") || !root["demonstrations"].is_array()) {
    throw InputError("demonstrations file '" + path.string() + "' has no \"demonstrations\" list; expected {\"provenance\": {...}, "
                     "\"demonstrations\": [...]}");
  }
  const json& items = root["demonstrations"];
  if (items.size() > kMaxDemonstrations) {
    throw InputError("demonstrations file '" + path.string() + "' holds " + std::to_string(items.size()) +
                     " demonstrations; the limit is " + std::to_string(kMaxDemonstrations));
  }
  DemonstrationSet set;
  set.provenance = root.value("provenance", json::object());
  for (std::size_t i = 0; i < items.size(); ++i) {
    try {
      set.items.push_back(FromJson(items[i]));
    } catch (const std::exception& e) {
      throw InputError("demonstrations file '" + path.string() + "', demonstration " + std::to_string(i) + ": " + e.what());
    }
  }
  return set;
}

void SaveDemonstrations(const DemonstrationSet& set, const fs::path& path) {
  json items = json::array();
  for (const Demonstration& d : set.items) items.push_back(ToJson(d));
  std::ofstream out(path);
  if (!out) throw InputError("cannot write the demonstrations file '" + path.string() + "'");
  out << json{{"provenance", set.provenance}, {"demonstrations", items}}.dump(1) << "\n";
  if (!out) throw InputError("cannot write the demonstrations file '" + path.string() + "'");
}

fs::path DefaultDemonstrationsPath() { return AssetPath("demonstrations/table1.json"); }

std::string DemonstrationsFor(const DemonstrationSet& set, const std::string& category, const std::string& family, int count) {
  std::ostringstream text;
  int shown = 0;
  for (const Demonstration& d : set.items) {
    if (shown >= count) break;
    if (d.category != category || d.family == family) continue;
    if (shown > 0) text << "\n";
    text << "Demonstration " << ++shown << "\n";
    text << "Instruction: " << d.instruction << "\n";
    for (const std::string& line : d.feedback) text << "Feedback: " << line << "\n";
    text << "Tasks: " << vocab::FormatTaskList(d.tasks) << "\n";
    text << Trim(d.environment) << "\n";
    text << "Poses: " << vocab::FormatPoseList(d.poses) << "\n";
  }
  return text.str();
}

}  // namespace kecra::harness
