// Parse accuracy of the reference planner's language reading on a labelled corpus written for the
// purpose, apart from the planner's lexicon and the scripted operator's templates
// (tests/planner/data/instructions.yaml, corrections.yaml). Accuracy per kind is printed; the test
// enforces floors, not perfection: the corpus measures how the planner copes with words it was
// not built around.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "kecra/planner/language.hpp"
#include "planner_fixture.hpp"

namespace kecra::planner {
namespace {

using testing::Lex;

// The four cubes and the two distractors, in the environment format perception writes.
std::vector<EnvObject> Objects() {
  std::vector<testing::Placed> layout = testing::DefaultLayout();
  layout.push_back({"beer can", 0.85, 0.0});
  layout.push_back({"gear", 0.85, 0.15});
  return testing::EnvObjects(layout);
}

YAML::Node Corpus(const char* name) { return YAML::LoadFile(std::string(KECRA_PLANNER_TEST_DATA) + "/" + name); }

std::string Get(const YAML::Node& node, const char* key) { return node[key] ? node[key].as<std::string>() : std::string(); }

// The relation a parsed step stands for: its resolved relation, or the only reading of its group.
std::string ReadingOf(const Step& s) {
  if (!s.relation.empty()) return s.relation;
  const RelationGroup* g = Lex().FindGroup(s.group);
  return g && g->readings.size() == 1 ? g->readings.front() : std::string();
}

// The relation groups of the lexicon an ambiguous class of the corpus may be read as.
bool GroupMatches(const std::string& expected, const std::string& group) {
  if (expected == "beside") return group == "beside";
  if (expected == "next_to" || expected == "near") return group == "next to" || group == "near";
  return false;
}

struct Tally {
  std::map<std::string, std::pair<int, int>> by_kind;  // kind -> (right, total)
  void Add(const std::string& kind, bool right) {
    by_kind[kind].second += 1;
    by_kind[kind].first += right;
  }
  double Rate(const std::string& kind) const {
    const auto& [right, total] = by_kind.at(kind);
    return total == 0 ? 1.0 : static_cast<double>(right) / total;
  }
  double Overall() const {
    int right = 0, total = 0;
    for (const auto& [kind, rt] : by_kind) {
      right += rt.first;
      total += rt.second;
    }
    return total == 0 ? 1.0 : static_cast<double>(right) / total;
  }
  void Print(const char* what) const {
    std::cout << what << " parse accuracy by kind:\n";
    for (const auto& [kind, rt] : by_kind) {
      std::cout << "  " << std::left << std::setw(18) << kind << rt.first << "/" << rt.second << " (" << std::fixed
                << std::setprecision(0) << 100.0 * rt.first / rt.second << " %)\n";
    }
    std::cout << "  overall " << std::fixed << std::setprecision(1) << 100.0 * Overall() << " %\n";
  }
};

// Floors: the share of the corpus that must be read right, overall and in every kind.
constexpr double kInstructionFloor = 0.90;
constexpr double kInstructionKindFloor = 0.80;
constexpr double kCorrectionFloor = 0.85;
constexpr double kCorrectionKindFloor = 0.75;

TEST(LanguageCorpusTest, InstructionsAreReadIntoTheirSteps) {
  const YAML::Node corpus = Corpus("instructions.yaml");
  ASSERT_GE(corpus.size(), 150u);
  const std::vector<EnvObject> objects = Objects();
  Tally tally;
  for (const YAML::Node& entry : corpus) {
    const std::string text = Get(entry, "text");
    const InstructionParse parse = ParseInstruction(Lex(), text, objects);
    std::vector<const Step*> moves;
    for (const Step& s : parse.steps) {
      if (s.kind == StepKind::kMove) moves.push_back(&s);
    }
    const YAML::Node steps = entry["steps"];
    bool right = parse.understood && moves.size() == steps.size();
    for (std::size_t i = 0; right && i < steps.size(); ++i) {
      const Step& s = *moves[i];
      const std::string relation = Get(steps[i], "relation");
      right = s.object == Get(steps[i], "object") && s.reference == Get(steps[i], "reference") &&
              (ReadingOf(s) == relation || GroupMatches(relation, s.group));
    }
    tally.Add(Get(entry, "kind"), right);
    if (!right) {
      std::cout << "  miss [" << Get(entry, "kind") << "] " << text << " ->";
      for (const Step& s : parse.steps) std::cout << " {" << s.object << " " << (s.relation.empty() ? s.group : s.relation) << " " << s.reference << "}";
      std::cout << (parse.understood ? "" : " (not understood)") << "\n";
    }
  }
  tally.Print("instruction");
  EXPECT_GE(tally.Overall(), kInstructionFloor);
  for (const auto& [kind, rt] : tally.by_kind) EXPECT_GE(tally.Rate(kind), kInstructionKindFloor) << kind;
}

bool Near(double a, double b) { return std::abs(a - b) <= 0.006; }

// The relation group a preference word of the corpus names.
std::string GroupOfWord(const std::string& word) {
  static const std::map<std::string, std::string> kGroups = {
      {"beside", "beside"}, {"next_to", "next to"}, {"near", "near"}, {"in_front_of", "in front"}, {"behind", "behind"}};
  const auto it = kGroups.find(word);
  return it == kGroups.end() ? word : it->second;
}

// Whether the knowledge read from one correction holds what its label says.
bool Understood(const std::string& kind, const YAML::Node& expect, const FeedbackKnowledge& kb) {
  const std::string object = Get(expect, "object"), relation = Get(expect, "relation");
  const auto has = [](const auto& map, const auto& key) { return map.count(key) > 0; };
  if (kind == "relation") {
    if (!has(kb.relation_for, object) || kb.relation_for.at(object) != relation) return false;
    return !expect["reference"] || (has(kb.reference_for, object) && kb.reference_for.at(object) == Get(expect, "reference"));
  }
  if (kind == "exclude") {
    for (const std::string& key : {object, std::string("*")}) {
      if (has(kb.excluded, key) && kb.excluded.at(key).count(relation)) return true;
    }
    return false;
  }
  if (kind == "preference") {
    const std::string group = GroupOfWord(Get(expect, "word"));
    if (has(kb.preference, group)) return kb.preference.at(group) == relation;
    const bool ambiguous = group == "beside" || group == "next to" || group == "near";
    return ambiguous && has(kb.preference, std::string("*")) && kb.preference.at("*") == relation;
  }
  if (kind == "distance") {
    const double meters = expect["meters"].as<double>();
    return std::any_of(kb.distance.begin(), kb.distance.end(), [&](const auto& d) { return std::abs(d.second - meters) <= 0.016; });
  }
  if (kind == "reach") return kb.unreachable.count({Get(expect, "arm"), object}) > 0;
  if (kind == "handover") return kb.force_handover.count(object) > 0;
  if (kind == "arm") return has(kb.arm_for, object) && kb.arm_for.at(object) == Get(expect, "arm");
  if (kind == "drop") return kb.dropped.count(object) > 0;
  if (kind == "offset") {
    if (!has(kb.target_shift, object)) return false;
    const Point& shift = kb.target_shift.at(object);
    return Near(shift.x, expect["shift"][0].as<double>()) && Near(shift.y, expect["shift"][1].as<double>());
  }
  if (kind == "shortfall") return has(kb.shortfall, object) && Near(kb.shortfall.at(object), expect["meters"].as<double>());
  if (kind == "wrong_object") {
    const std::string instead = Get(expect, "instead_of");
    return has(kb.object_for, instead) && kb.object_for.at(instead) == object;
  }
  if (kind == "missing_step") {
    return std::any_of(kb.missing_steps.begin(), kb.missing_steps.end(), [&](const MissingStep& m) {
      return m.object == object && m.relation == relation && m.reference == Get(expect, "reference");
    });
  }
  return false;
}

TEST(LanguageCorpusTest, CorrectionsAreReadIntoWhatTheyAskFor) {
  const YAML::Node corpus = Corpus("corrections.yaml");
  ASSERT_GE(corpus.size(), 300u);
  const std::vector<EnvObject> objects = Objects();
  Tally tally;
  for (const YAML::Node& entry : corpus) {
    const std::string kind = Get(entry, "kind"), text = Get(entry, "text");
    const YAML::Node context = entry["context"];
    const std::string object = context ? Get(context, "object") : std::string();
    PlanContext plan;
    if (context && context["planned"] && !object.empty()) plan.relation[object] = Get(context, "planned");
    if (context && context["arm"] && !object.empty()) plan.arm[object] = Get(context, "arm");
    FeedbackKnowledge kb;
    ReadFeedback(Lex(), {text}, objects, object, plan, kb);
    const bool right = Understood(kind, entry["expect"], kb);
    tally.Add(kind, right);
    if (!right) std::cout << "  miss [" << kind << "] " << text << "\n";
  }
  tally.Print("correction");
  EXPECT_GE(tally.Overall(), kCorrectionFloor);
  for (const auto& [kind, rt] : tally.by_kind) EXPECT_GE(tally.Rate(kind), kCorrectionKindFloor) << kind;
}

}  // namespace
}  // namespace kecra::planner
