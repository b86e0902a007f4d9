#include "kecra/agent/prompts.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"

namespace kecra::agent {
namespace {

constexpr const char* kRequired[] = {"plan_tasks.system", "plan_tasks.user", "task_reask.user",
                                     "generate_poses.system", "generate_poses.user", "pose_fix.user",
                                     "prompt_only.system", "prompt_only.user"};

}  // namespace

PromptLibrary PromptLibrary::Load(const std::filesystem::path& folder) {
  if (!std::filesystem::is_directory(folder)) {
    throw InputError("prompt folder '" + folder.string() + "' does not exist");
  }
  PromptLibrary library;
  library.folder_ = folder;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".txt") continue;
    std::ifstream file(entry.path());
    std::stringstream text;
    text << file.rdbuf();
    library.templates_[entry.path().stem().string()] = text.str();
  }
  for (const char* name : kRequired) library.Template(name);
  return library;
}

PromptLibrary PromptLibrary::LoadDefault() { return Load(AssetPath("prompts")); }

const std::string& PromptLibrary::Template(const std::string& name) const {
  const auto it = templates_.find(name);
  if (it == templates_.end()) {
    throw InputError("prompt template '" + name + ".txt' is missing in " + folder_.string());
  }
  return it->second;
}

std::string PromptLibrary::Render(const std::string& name, const std::map<std::string, std::string>& values) const {
  const std::string& text = Template(name);
  std::string out;
  std::set<std::string> used;
  for (std::size_t i = 0; i < text.size(); ++i) {
    // A placeholder is {identifier}; other braces (JSON examples in the text) are copied as they are.
    if (text[i] == '{') {
      std::size_t end = i + 1;
      while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) ++end;
      if (end < text.size() && text[end] == '}' && end > i + 1) {
        const std::string key = text.substr(i + 1, end - i - 1);
        const auto it = values.find(key);
        if (it == values.end()) {
          throw InputError("prompt template '" + name + ".txt' needs a value for {" + key + "}");
        }
        out += it->second;
        used.insert(key);
        i = end;
        continue;
      }
    }
    out += text[i];
  }
  for (const auto& [key, value] : values) {
    if (!used.count(key)) throw InputError("prompt template '" + name + ".txt' has no placeholder {" + key + "}");
  }
  return out;
}

}  // namespace kecra::agent
