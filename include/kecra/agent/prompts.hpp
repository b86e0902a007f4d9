// Prompt templates as files under assets/prompts/, with named {placeholders}.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace kecra::agent {

class PromptLibrary {
 public:
  // Reads every *.txt file of `folder` (default: assets/prompts). Throws InputError naming a
  // missing folder or a required template that is absent.
  static PromptLibrary Load(const std::filesystem::path& folder);
  static PromptLibrary LoadDefault();

  // The template `name` (file name without .txt) with every {placeholder} replaced. Throws
  // InputError naming the template and the placeholder when one is unfilled or unknown.
  std::string Render(const std::string& name, const std::map<std::string, std::string>& values) const;
  // The raw template text; throws InputError for an unknown name.
  const std::string& Template(const std::string& name) const;

 private:
  std::filesystem::path folder_;
  std::map<std::string, std::string> templates_;
};

}  // namespace kecra::agent
