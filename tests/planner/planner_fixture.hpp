// Test helpers: prompts rendered from the real templates of assets/prompts/ with an environment
// description in perception's format, as the agent renders them.
#pragma once

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/core/paths.hpp"
#include "kecra/llm/chat_model.hpp"
#include "kecra/planner/lexicon.hpp"
#include "kecra/planner/prompt.hpp"
#include "kecra/planner/reference_planner.hpp"

namespace kecra::planner::testing {

// An object at a world position (x, y) on the table (m); z of its centre 0.010 in base frames.
struct Placed {
  std::string name;
  double x, y;
  double z = 0.010;
};

// The default layout of the design brief plus the distractors.
inline std::vector<Placed> DefaultLayout() {
  return {{"red cube", 0.50, -0.475}, {"blue cube", 0.60, -0.40}, {"green cube", 0.70, 0.50},
          {"purple cube", 0.50, 0.40}};
}

// Environment text in the format of perception's description.
inline std::string Environment(const std::vector<Placed>& objects) {
  std::string out = "Environment (perception: rendered RGB-D):\n";
  for (const Placed& o : objects) {
    char line[400];
    // Right arm's base frame: y + 0.5; left arm's: y - 0.5 (world y).
    std::snprintf(line, sizeof line,
                  "- The %s is 0.051 m long, 0.050 m wide and 0.050 m high; its centre is at (%.3f, %.3f, %.3f) m in "
                  "the left arm's base frame and at (%.3f, %.3f, %.3f) m in the right arm's base frame.\n",
                  o.name.c_str(), o.x, o.y - 0.5, o.z, o.x, o.y + 0.5, o.z);
    out += line;
  }
  return out;
}

// The planner's lexicon, loaded once.
inline const Lexicon& Lex() {
  static const Lexicon lexicon = LoadLexicon(DefaultLexiconPath());
  return lexicon;
}

// The objects of a layout as the planner reads them from the environment description.
inline std::vector<EnvObject> EnvObjects(const std::vector<Placed>& layout = DefaultLayout()) {
  std::vector<EnvObject> out;
  std::istringstream in(Environment(layout));
  for (std::string line; std::getline(in, line);) {
    if (auto o = ParseEnvironmentLine(line)) out.push_back(*o);
  }
  return out;
}

inline std::string ReadAsset(const std::string& name) {
  std::ifstream in(AssetPath("prompts/" + name));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string Fill(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values) {
    const std::string mark = "{" + key + "}";
    for (std::size_t at = text.find(mark); at != std::string::npos; at = text.find(mark, at + value.size())) {
      text.replace(at, mark.size(), value);
    }
  }
  return text;
}

inline llm::ChatRequest Request(const std::string& system, const std::string& user) {
  llm::ChatRequest r;
  r.model = "reference";
  r.messages = {{llm::Role::kSystem, system}, {llm::Role::kUser, user}};
  return r;
}

inline llm::ChatRequest PlanTasks(const std::string& instruction, const std::string& environment,
                                  const std::string& feedback = "None", const std::string& examples = "None",
                                  const std::string& previous_plan = "None.") {
  return Request(ReadAsset("plan_tasks.system.txt"),
                 Fill(ReadAsset("plan_tasks.user.txt"),
                      {{"environment", environment}, {"examples", examples}, {"previous_plan", previous_plan},
                       {"feedback", feedback}, {"instruction", instruction}}));
}

inline llm::ChatRequest GeneratePoses(const std::string& instruction, const std::string& environment,
                                      const std::string& tasks, const std::string& feedback = "None") {
  return Request(ReadAsset("generate_poses.system.txt"),
                 Fill(ReadAsset("generate_poses.user.txt"),
                      {{"environment", environment}, {"tasks", tasks}, {"examples", "None"}, {"feedback", feedback},
                       {"instruction", instruction}}));
}

inline llm::ChatRequest PromptOnly(const std::string& instruction, const std::string& environment) {
  return Request(ReadAsset("prompt_only.system.txt"),
                 Fill(ReadAsset("prompt_only.user.txt"),
                      {{"demonstrations", ""}, {"environment", environment}, {"instruction", instruction}}));
}

// Appends a pose-fix turn (the previous answer, the problems) to a Generate Poses conversation.
inline void AppendFix(llm::ChatRequest& r, const std::string& previous, const std::string& errors) {
  r.messages.push_back({llm::Role::kAssistant, previous});
  r.messages.push_back(
      {llm::Role::kUser, Fill(ReadAsset("pose_fix.user.txt"), {{"previous_answer", previous}, {"errors", errors}})});
}

}  // namespace kecra::planner::testing
