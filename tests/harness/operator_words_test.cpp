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

using planner::testing::Lex;

std::vector<planner::EnvObject> Objects() { return planner::testing::EnvObjects(); }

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

#include "kecra/operators/scripted_operator.hpp"
#include "kecra/scenario/table1.hpp"

namespace kecra {
namespace {

// Every hidden preference of the Table 1 families can be stated in a correction the planner
// understands: the scripted operator's own preference correction (for a plan that read the
// ambiguous word another way), over a few seeds, is read as the preferred relation.
TEST(OperatorWordsTest, EveryHiddenPreferenceCanBeSaidInWordsThePlannerReads) {
  const auto scene = sim::SceneModel::LoadDefault();
  int families = 0, expressible = 0;
  // One-move families: every (word, meaning) pair of the suite occurs in them; a long-horizon plan
  // with one wrong word would be corrected for its other steps first.
  for (const scenario::Category category : {scenario::Category::kSingleArm, scenario::Category::kCrossArm}) {
    for (const scenario::Scenario& s : scenario::LoadCategory(scenario::CategoryDir(category), *scene)) {
      for (const char* word : {"beside", "next to", "in front of", "behind"}) {
        std::size_t variant = 0;
        while (variant < s.instructions.size() && s.instructions[variant].find(word) == std::string::npos) ++variant;
        if (variant == s.instructions.size()) continue;
        const auto meaning = s.preferences.Meaning(word);
        const std::vector<scenario::Predicate> relations = scenario::RequiredRelations(s);
        const auto wanted = std::find_if(relations.begin(), relations.end(), [&](const scenario::Predicate& p) { return p.kind == *meaning; });
        if (wanted == relations.end()) continue;
        ++families;
        const std::string object = scene->objects()[*scene->FindObject(wanted->objects[0])].display_name;
        const std::string reference = scene->objects()[*scene->FindObject(wanted->reference)].display_name;
        // A plan that reads the word the opposite way (or on top, for a reading with no opposite).
        const scenario::PredicateKind wrong_kind = scenario::Opposite(*meaning) != *meaning ? scenario::Opposite(*meaning)
                                                                                          : scenario::PredicateKind::kOnTop;
        // With the arms the default layout needs: the arm that reaches the object picks it, and
        // hands it over when the reference is on the other side.
        const auto side_of = [&](const std::string& body) {
          for (const scenario::Placement& p : scenario::DefaultLayout(s, *scene)) {
            if (p.object == body) return scenario::ReachingArm(p.position.x(), p.position.y()).value_or(vocab::Arm::kRight);
          }
          return vocab::Arm::kRight;
        };
        const vocab::Arm picker = side_of(wanted->objects[0]), placer = side_of(wanted->reference);
        std::vector<vocab::SubTask> tasks;
        vocab::SubTask task;
        task.object = object;
        task.action = vocab::Action::kPick;
        task.arm = picker;
        tasks.push_back(task);
        if (placer != picker) {
          task.action = vocab::Action::kHandover;
          tasks.push_back(task);
        }
        task.action = vocab::Action::kPlace;
        task.arm = placer;
        task.relation = scenario::RelationOf(wrong_kind);
        task.reference = reference;
        tasks.push_back(task);
        bool read = false;
        for (std::uint64_t seed = 0; seed < 4 && !read; ++seed) {
          operators::ScriptedOperator op(*scene, s, seed);
          dialogue::TaskReview review;
          review.instruction = s.instructions[variant];
          review.tasks = tasks;
          const dialogue::OperatorAnswer answer = op.ReviewTasks(review);
          if (answer.approved) continue;
          planner::PlanContext plan;
          plan.relation[object] = scenario::PredicateKindName(wrong_kind);
          planner::FeedbackKnowledge kb;
          planner::ReadFeedback(Lex(), {answer.correction}, Objects(), object, plan, kb);
          const std::string preferred = scenario::PredicateKindName(*meaning);
          read = (kb.relation_for.count(object) && kb.relation_for.at(object) == preferred) ||
                 std::any_of(kb.preference.begin(), kb.preference.end(), [&](const auto& p) { return p.second == preferred; });
          if (!read) std::cout << "  " << s.name << " (" << word << " = " << preferred << "): unread \"" << answer.correction << "\"\n";
        }
        expressible += read;
        EXPECT_TRUE(read) << s.name << ": the preference for '" << word << "' is never read from the operator's words";
      }
    }
  }
  std::cout << expressible << " of " << families << " hidden preferences read from the operator's correction\n";
  EXPECT_GT(families, 10);
}

}  // namespace
}  // namespace kecra
