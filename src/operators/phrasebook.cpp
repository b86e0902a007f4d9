#include "kecra/operators/phrasebook.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <set>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/core/text.hpp"

namespace kecra::operators {
namespace {

// The message kinds and the placeholders each may use.
const std::map<std::string, std::set<std::string>>& KindPlaceholders() {
  static const std::set<std::string> task = {"object", "arm", "other", "reference", "got", "want", "word", "meaning", "n",
                                             "target", "step", "step_verb", "goal"};
  static const std::set<std::string> result = {"o", "r", "d", "where", "rel", "opp", "want", "along", "away", "deg"};
  static const std::set<std::string> piece = {"d"};
  static const std::map<std::string, std::set<std::string>> kinds = {
      {"approve_tasks", {}},          {"empty_plan", task},        {"unknown_object", task},
      {"unreachable", task},          {"reach_handover_hint", {}}, {"missing_handover", task},
      {"not_held", task},             {"preference", task},        {"wrong_relation", task},
      {"wrong_side_of_reference", task}, {"wrong_reference", task}, {"wrong_object", task},
      {"missing_step", task},         {"approve_result", {}},      {"off_table", result},
      {"dropped", result},            {"missed_on_top_table", result}, {"missed_on_top_offset", result},
      {"wrong_side", result},         {"step_to_do", result},      {"too_close", result},
      {"too_far", result},            {"off_line", result},        {"not_on_table", result},
      {"missed_point", result},       {"tipped", result},          {"where_towards_arms", piece},
      {"where_away_from_arms", piece}, {"where_left", piece},       {"where_right", piece}};
  return kinds;
}

std::vector<std::string> Strings(const YAML::Node& node, const std::string& where) {
  if (!node.IsSequence() || node.size() == 0) throw InputError(where + " is not a non-empty list of strings");
  std::vector<std::string> out;
  for (const auto& item : node) {
    if (!item.IsScalar()) throw InputError(where + " holds something that is not a string");
    out.push_back(item.Scalar());
  }
  return out;
}

// The placeholders a template uses ("{object}" -> "object"); throws for an unclosed brace.
std::set<std::string> PlaceholdersOf(const std::string& text, const std::string& where) {
  std::set<std::string> out;
  for (std::size_t open = text.find('{'); open != std::string::npos; open = text.find('{', open + 1)) {
    const std::size_t close = text.find('}', open);
    if (close == std::string::npos) throw InputError(where + ": unclosed '{' in \"" + text + "\"");
    out.insert(text.substr(open + 1, close - open - 1));
  }
  return out;
}

std::map<scenario::PredicateKind, std::vector<std::string>> KindLists(const YAML::Node& node, const std::string& where) {
  if (!node.IsMap()) throw InputError(where + " is not a map of relation name -> phrases");
  std::map<scenario::PredicateKind, std::vector<std::string>> out;
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    const auto kind = ValueOf(scenario::kPredicateKindNames, name);
    if (!kind) throw InputError(where + "." + name + ": not a relation name");
    out[*kind] = Strings(kv.second, where + "." + name);
  }
  return out;
}

}  // namespace

std::string FillTemplate(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values) {
    const std::string slot = "{" + key + "}";
    for (std::size_t at = text.find(slot); at != std::string::npos; at = text.find(slot, at + value.size())) {
      text.replace(at, slot.size(), value);
    }
  }
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text;
}

Phrasebook Phrasebook::Load(const std::filesystem::path& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    throw InputError("cannot read the operator's phrases " + path.string() + ": " + e.what());
  }
  if (!root.IsMap()) throw InputError(path.string() + ": expected a map of message kind -> templates");
  Phrasebook book;
  for (const auto& [kind, allowed] : KindPlaceholders()) {
    const std::string where = path.string() + ": " + kind;
    if (!root[kind]) throw InputError(where + " is missing");
    book.lists_[kind] = Strings(root[kind], where);
    for (const std::string& text : book.lists_[kind]) {
      for (const std::string& placeholder : PlaceholdersOf(text, where)) {
        if (!allowed.count(placeholder)) throw InputError(where + ": unknown placeholder {" + placeholder + "} in \"" + text + "\"");
      }
    }
  }
  if (!root["relation_phrases"] || !root["meanings"]) throw InputError(path.string() + ": relation_phrases and meanings are required");
  book.relation_phrases_ = KindLists(root["relation_phrases"], path.string() + ": relation_phrases");
  book.meanings_ = KindLists(root["meanings"], path.string() + ": meanings");
  for (const char* name : {"on_top", "left_of", "right_of", "in_front_of", "behind", "at"}) {
    if (!book.relation_phrases_.count(*ValueOf(scenario::kPredicateKindNames, name))) {
      throw InputError(path.string() + ": relation_phrases." + name + " is missing");
    }
  }
  for (const char* name : {"on_top", "left_of", "right_of", "in_front_of", "behind"}) {
    if (!book.meanings_.count(*ValueOf(scenario::kPredicateKindNames, name))) {
      throw InputError(path.string() + ": meanings." + name + " is missing");
    }
  }
  return book;
}

const Phrasebook& Phrasebook::Default() {
  static const Phrasebook book = Load(AssetPath("operator/phrases.yaml"));
  return book;
}

const std::vector<std::string>& Phrasebook::Templates(const std::string& kind) const {
  const auto it = lists_.find(kind);
  if (it == lists_.end()) throw InputError("the operator has no phrases of kind '" + kind + "'");
  return it->second;
}

const std::vector<std::string>& Phrasebook::RelationPhrases(scenario::PredicateKind kind) const {
  const auto it = relation_phrases_.find(kind);
  return it == relation_phrases_.end() ? relation_phrases_.begin()->second : it->second;
}

const std::vector<std::string>& Phrasebook::Meanings(scenario::PredicateKind kind) const {
  const auto it = meanings_.find(kind);
  return it == meanings_.end() ? meanings_.begin()->second : it->second;
}

}  // namespace kecra::operators
