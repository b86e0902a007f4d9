// The scripted operator's words, loaded from assets/operator/phrases.yaml (written apart from the
// planner): per message kind a list of templates with {placeholders}, the relation phrases and
// meanings it says, and the pieces of an offset ("2.5 cm towards the arms"). The file is checked
// when it is loaded: every kind present, only its own placeholders, no empty list.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "kecra/scenario/scenario.hpp"

namespace kecra::operators {

class Phrasebook {
 public:
  // Loads and checks a phrase file. Throws InputError naming the file, the key and the problem.
  static Phrasebook Load(const std::filesystem::path& path);
  // assets/operator/phrases.yaml, loaded once (thread-safe); throws like Load.
  static const Phrasebook& Default();

  // The templates of a message kind, e.g. "wrong_relation"; throws InputError for an unknown kind.
  const std::vector<std::string>& Templates(const std::string& kind) const;
  // How the operator says a relation before "the blue cube": "to the left of", "left of", ...
  const std::vector<std::string>& RelationPhrases(scenario::PredicateKind kind) const;
  // What an ambiguous word means to the operator, e.g. "on its left" (directional kinds and on_top).
  const std::vector<std::string>& Meanings(scenario::PredicateKind kind) const;
  // Every message kind with its templates (tests, listings).
  const std::map<std::string, std::vector<std::string>>& kinds() const { return lists_; }

 private:
  std::map<std::string, std::vector<std::string>> lists_;
  std::map<scenario::PredicateKind, std::vector<std::string>> relation_phrases_;
  std::map<scenario::PredicateKind, std::vector<std::string>> meanings_;
};

// Replaces every "{key}" of `text` with its value and capitalises the first letter.
std::string FillTemplate(std::string text, const std::map<std::string, std::string>& values);

}  // namespace kecra::operators
