// How well the offline planner reads the scripted operator's words: every template of the
// operator's phrase book (written apart from the planner), filled for a sample situation, read by
// the planner's feedback reader. Reported per kind; the test enforces a floor, not perfection.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "kecra/core/units.hpp"
#include "kecra/operators/phrasebook.hpp"
#include "kecra/planner/language.hpp"
#include "../planner/planner_fixture.hpp"

namespace kecra {
namespace {

using operators::FillTemplate;
using operators::Phrasebook;
using scenario::PredicateKind;

const planner::Lexicon& Lex() {
  static const planner::Lexicon lexicon = planner::LoadLexicon(planner::DefaultLexiconPath());
  return lexicon;
}

std::vector<planner::EnvObject> Objects() {
  std::vector<planner::EnvObject> out;
  std::istringstream in(planner::testing::Environment(planner::testing::DefaultLayout()));
  for (std::string line; std::getline(in, line);) {
    if (auto o = planner::ParseEnvironmentLine(line)) out.push_back(*o);
  }
  return out;
}

TEST(OperatorWordsTest, ThePlannerReadsTheOperatorsCorrections) {
  const Phrasebook& book = Phrasebook::Default();
  const auto first = [&](PredicateKind kind) { return book.RelationPhrases(kind).front(); };
  // The sample situation: the plan put the red cube to the right of the blue cube with the right
  // arm; the operator wants it on the left.
  planner::PlanContext plan;
  plan.relation["red cube"] = "right_of";
  plan.arm["red cube"] = "right";
  std::map<std::string, std::pair<int, int>> tally;  // kind -> (read right, templates)
  const auto check = [&](const std::string& kind, const std::map<std::string, std::string>& values,
                         const std::function<bool(const planner::FeedbackKnowledge&)>& right) {
    for (const std::string& t : book.Templates(kind)) {
      const std::string text = FillTemplate(t, values);
      planner::FeedbackKnowledge kb;
      planner::ReadFeedback(Lex(), {text}, Objects(), "red cube", plan, kb);
      const bool ok = right(kb);
      tally[kind].first += ok;
      tally[kind].second += 1;
      if (!ok) std::cout << "  unread [" << kind << "] " << text << "\n";
    }
  };
  const std::map<std::string, std::string> task = {
      {"object", "red cube"}, {"arm", "right"}, {"other", "left"}, {"reference", "blue cube"},
      {"got", first(PredicateKind::kRightOf) + " it"}, {"want", first(PredicateKind::kLeftOf)},
      {"word", "\"beside\""}, {"meaning", book.Meanings(PredicateKind::kLeftOf).front()}, {"n", "2"},
      {"target", "on top of the purple cube"}, {"step", "the green cube on top of the red cube"},
      {"step_verb", "put the green cube on top of the red cube"}};
  const auto relation_left = [](const planner::FeedbackKnowledge& kb) {
    return (kb.relation_for.count("red cube") && kb.relation_for.at("red cube") == "left_of") ||
           (kb.preference.count("beside") && kb.preference.at("beside") == "left_of");
  };
  check("preference", task, relation_left);
  check("wrong_relation", task, relation_left);
  check("wrong_side_of_reference", task, relation_left);
  check("unreachable", task, [](const planner::FeedbackKnowledge& kb) { return kb.unreachable.count({"right", "red cube"}) > 0; });
  check("missing_handover", task, [](const planner::FeedbackKnowledge& kb) { return kb.force_handover.count("red cube") > 0; });
  auto wrong = task;
  wrong["got"] = "blue cube";
  wrong["reference"] = "purple cube";
  check("wrong_object", wrong, [](const planner::FeedbackKnowledge& kb) {
    return kb.object_for.count("blue cube") && kb.object_for.at("blue cube") == "red cube";
  });
  check("missing_step", task, [](const planner::FeedbackKnowledge& kb) {
    return std::any_of(kb.missing_steps.begin(), kb.missing_steps.end(), [](const planner::MissingStep& m) {
      return m.object == "green cube" && m.relation == "on_top" && m.reference == "red cube";
    });
  });
  const std::map<std::string, std::string> result = {
      {"o", "red cube"}, {"r", "blue cube"}, {"rel", first(PredicateKind::kLeftOf)}, {"opp", first(PredicateKind::kRightOf)},
      {"want", "9.0"}, {"along", "4.0"}, {"away", "18.0"}, {"deg", "80"}, {"d", "2.5"},
      {"where", FillTemplate(book.Templates("where_towards_arms").front(), {{"d", "2.5"}})}};
  check("dropped", result, [](const planner::FeedbackKnowledge& kb) { return kb.dropped.count("red cube") > 0; });
  check("wrong_side", result, relation_left);
  check("step_to_do", result, [&](const planner::FeedbackKnowledge& kb) {
    return relation_left(kb) || std::any_of(kb.missing_steps.begin(), kb.missing_steps.end(), [](const planner::MissingStep& m) {
             return m.object == "red cube" && m.relation == "left_of";
           });
  });
  // Off the top centre by 2.5 cm towards the arms: the target moves 2.5 cm away from them.
  const auto shifted_out = [](const planner::FeedbackKnowledge& kb) {
    return kb.target_shift.count("red cube") && std::abs(kb.target_shift.at("red cube").x - 0.025) < 0.003;
  };
  auto on_top = result;
  on_top["rel"] = first(PredicateKind::kOnTop);
  int with_where = 0;
  for (const char* kind : {"missed_on_top_offset", "missed_on_top_table"}) {
    for (const std::string& t : book.Templates(kind)) with_where += t.find("{where}") != std::string::npos;
  }
  std::map<std::string, std::pair<int, int>> where_tally;
  for (const char* kind : {"missed_on_top_offset", "missed_on_top_table"}) {
    for (const std::string& t : book.Templates(kind)) {
      if (t.find("{where}") == std::string::npos) continue;
      planner::FeedbackKnowledge kb;
      planner::ReadFeedback(Lex(), {FillTemplate(t, on_top)}, Objects(), "red cube", plan, kb);
      tally["offset (where)"].first += shifted_out(kb);
      tally["offset (where)"].second += 1;
      if (!shifted_out(kb)) std::cout << "  unread [offset] " << FillTemplate(t, on_top) << "\n";
    }
  }
  EXPECT_GT(with_where, 0);
  int right = 0, total = 0;
  std::cout << "the operator's words read by the planner, by kind:\n";
  for (const auto& [kind, rt] : tally) {
    std::cout << "  " << std::left << std::setw(24) << kind << rt.first << "/" << rt.second << "\n";
    right += rt.first;
    total += rt.second;
  }
  const double rate = static_cast<double>(right) / total;
  std::cout << "  overall " << std::fixed << std::setprecision(1) << 100.0 * rate << " %\n";
  EXPECT_GE(rate, 0.80);
}

}  // namespace
}  // namespace kecra
