#include "kecra/planner/language.hpp"

#include <gtest/gtest.h>

#include "kecra/core/error.hpp"
#include "kecra/planner/prompt.hpp"
#include "planner_fixture.hpp"

namespace kecra::planner {
namespace {

using testing::Lex;

std::vector<EnvObject> Objects() { return testing::EnvObjects(); }

TEST(PlannerLanguageTest, ReadsPerceptionEnvironmentLines) {
  const auto o = ParseEnvironmentLine(
      "- The red cube is 0.051 m long, 0.050 m wide and 0.050 m high; its centre is at (0.501, -0.975, 0.010) m in "
      "the left arm's base frame and at (0.501, 0.025, 0.010) m in the right arm's base frame.");
  ASSERT_TRUE(o);
  EXPECT_EQ(o->name, "red cube");
  EXPECT_TRUE(o->found);
  EXPECT_DOUBLE_EQ(o->centre.y, 0.025);
  EXPECT_DOUBLE_EQ(o->size.x, 0.051);
  const auto missing = ParseEnvironmentLine("- The yellow cube was not found.");
  ASSERT_TRUE(missing);
  EXPECT_FALSE(missing->found);
  EXPECT_FALSE(ParseEnvironmentLine("Environment (perception: rendered RGB-D):"));
}

TEST(PlannerLanguageTest, SplitsClausesAndResolvesAnaphora) {
  const auto p = ParseInstruction(Lex(), "Pick up the green block, put it onto the blue one and after that move it next to the purple box.",
                                  Objects());
  ASSERT_TRUE(p.understood);
  ASSERT_EQ(p.steps.size(), 2u);
  EXPECT_EQ(p.steps[0].object, "green cube");
  EXPECT_EQ(p.steps[0].group, "on top");
  EXPECT_EQ(p.steps[0].reference, "blue cube");
  EXPECT_EQ(p.steps[1].object, "green cube");
  EXPECT_EQ(p.steps[1].group, "next to");
  EXPECT_EQ(p.steps[1].reference, "purple cube");
}

TEST(PlannerLanguageTest, ReadsFrontedDestinationsRelativeClausesAndBefore) {
  const auto fronted = ParseInstruction(Lex(), "Next to the green block: that is where the red block goes.", Objects());
  ASSERT_TRUE(fronted.understood);
  ASSERT_EQ(fronted.steps.size(), 1u);
  EXPECT_EQ(fronted.steps[0].object, "red cube");
  EXPECT_EQ(fronted.steps[0].reference, "green cube");
  const auto relative = ParseInstruction(Lex(), "Take the blue block, which is on the right, and set it onto the purple block.", Objects());
  ASSERT_TRUE(relative.understood);
  ASSERT_EQ(relative.steps.size(), 1u);
  EXPECT_EQ(relative.steps[0].object, "blue cube");
  EXPECT_EQ(relative.steps[0].reference, "purple cube");
  const auto before = ParseInstruction(
      Lex(), "Before stacking the red cube on the blue cube, put the green cube to the right of the purple cube.", Objects());
  ASSERT_EQ(before.steps.size(), 2u);
  EXPECT_EQ(before.steps[0].object, "green cube");
  EXPECT_EQ(before.steps[1].object, "red cube");
  const auto overlap = ParseInstruction(Lex(), "Could you move the red cube so that it sits atop on the left side of the blue cube?", Objects());
  ASSERT_EQ(overlap.steps.size(), 1u);
  EXPECT_EQ(overlap.steps[0].group, "left");
  const auto possessive = ParseInstruction(Lex(), "Move the red cube to the blue cube's left side.", Objects());
  ASSERT_EQ(possessive.steps.size(), 1u);
  EXPECT_EQ(possessive.steps[0].relation, "left_of");
}

TEST(PlannerLanguageTest, ReadsPreferencesReachAndCorrectionsInFeedback) {
  FeedbackKnowledge kb;
  ReadFeedback(Lex(),
               {"by beside I mean on its left", "next to means within 8 cm",
                "The right arm can't reach the purple cube, hand it over first.",
                "the red cube is 3 cm short of the blue cube's top centre", "the green cube dropped"},
               Objects(), "red cube", PlanContext{}, kb);
  EXPECT_EQ(kb.preference.at("beside"), "left_of");
  EXPECT_NEAR(kb.distance.at("next to"), 0.065, 1e-9);
  EXPECT_TRUE(kb.unreachable.count({"right", "purple cube"}));
  EXPECT_TRUE(kb.force_handover.count("purple cube"));
  EXPECT_NEAR(kb.shortfall.at("red cube"), 0.03, 1e-9);
  EXPECT_TRUE(kb.dropped.count("green cube"));
  FeedbackKnowledge pose;
  ReadFeedback(Lex(), {"the red cube is 2.5 cm off the blue cube's top centre, 2.5 cm towards the arms and 1.0 cm to the right."},
               Objects(), "red cube", PlanContext{}, pose);
  EXPECT_NEAR(pose.target_shift.at("red cube").x, 0.025, 1e-9);
  EXPECT_NEAR(pose.target_shift.at("red cube").y, 0.01, 1e-9);
  // A word named in one sentence, its meaning stated in the next: a preference, no move of "it".
  FeedbackKnowledge two;
  ReadFeedback(Lex(), {"That isn't what I meant by \"near\". For me it means in front of it."}, Objects(), "red cube", PlanContext{}, two);
  EXPECT_EQ(two.preference.at("near"), "in_front_of");
  EXPECT_FALSE(two.relation_for.count("red cube"));
  FeedbackKnowledge side;
  ReadFeedback(Lex(), {"it sits to the right of the blue cube now; I want it on the left, about 9 cm away."}, Objects(), "red cube",
               PlanContext{}, side);
  EXPECT_EQ(side.relation_for.at("red cube"), "left_of");
  EXPECT_TRUE(side.excluded.at("red cube").count("right_of"));
  EXPECT_NEAR(side.distance.at("*"), 0.09, 1e-9);
  FeedbackKnowledge fix;
  ReadFeedback(Lex(), {"No, it should go to the right of the blue cube."}, Objects(), "red cube", PlanContext{}, fix);
  EXPECT_EQ(fix.relation_for.at("red cube"), "right_of");
}

// The misreadings an audit found, pinned: "the other side" against the plan, negation scope,
// a sentence-initial relation, a correction that states the wrong result after the wanted one,
// and the modal "can".
TEST(PlannerLanguageTest, TheAuditsMisreadingsStayFixed) {
  PlanContext plan;
  plan.relation["red cube"] = "right_of";
  for (const char* other : {"no, put it on the other side", "not that side, the other one", "flip it to the opposite side"}) {
    FeedbackKnowledge kb;
    ReadFeedback(Lex(), {other}, Objects(), "red cube", plan, kb);
    EXPECT_EQ(kb.relation_for["red cube"], "left_of") << other;
  }
  FeedbackKnowledge scope;
  ReadFeedback(Lex(), {"that's wrong, the red cube should be left of the blue one"}, Objects(), "red cube", plan, scope);
  EXPECT_EQ(scope.relation_for["red cube"], "left_of");
  EXPECT_EQ(scope.reference_for["red cube"], "blue cube");
  FeedbackKnowledge initial;
  ReadFeedback(Lex(), {"Nope. Left of the blue cube."}, Objects(), "red cube", plan, initial);
  EXPECT_EQ(initial.relation_for["red cube"], "left_of");
  EXPECT_FALSE(initial.relation_for.count("blue cube"));
  FeedbackKnowledge spot;
  ReadFeedback(Lex(), {"wrong spot: I asked for the red cube left of the blue cube; the plan puts it to the right of it"},
               Objects(), "red cube", plan, spot);
  EXPECT_EQ(spot.relation_for["red cube"], "left_of");
  const InstructionParse modal = ParseInstruction(Lex(), "can the purple one be placed on the red one?", Objects());
  ASSERT_TRUE(modal.understood);
  ASSERT_EQ(modal.steps.size(), 1u);
  EXPECT_EQ(modal.steps[0].object, "purple cube");
  EXPECT_EQ(modal.steps[0].reference, "red cube");
  const InstructionParse synonyms = ParseInstruction(Lex(), "stack the scarlet cube upon the navy cube", Objects());
  ASSERT_TRUE(synonyms.understood);
  EXPECT_EQ(synonyms.steps[0].object, "red cube");
  EXPECT_EQ(synonyms.steps[0].reference, "blue cube");
}

TEST(PlannerLanguageTest, SimilarityMasksObjectWords) {
  EXPECT_DOUBLE_EQ(InstructionSimilarity(Lex(), "Put the red cube on the blue cube", "put the green block on the purple box"), 1.0);
  EXPECT_LT(InstructionSimilarity(Lex(), "Put the red cube on the blue cube", "Flibber wug"), 0.1);
}

TEST(PlannerLanguageTest, BadLexiconNamesFileAndKey) {
  const auto path = std::filesystem::temp_directory_path() / "kecra_bad_lexicon.yaml";
  {
    std::ofstream out(path);
    out << "version: 1\nsynonyms: {}\ncolours: [red]\nnouns: {cube: [cube]}\nanaphora: [it]\nverbs: {move: [put]}\n";
  }
  try {
    LoadLexicon(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("verbs.stack"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kecra::planner
