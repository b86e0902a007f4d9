// The scripted operator: approves right plans for each category, corrects wrong ones by naming
// the problem, is reproducible per seed and varies its words across seeds, and judges executed
// results from the physics state with numbers.
#include "kecra/operators/scripted_operator.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/core/text.hpp"
#include "kecra/scenario/table1.hpp"

namespace kecra::operators {
namespace {

using vocab::Action;
using vocab::SubTask;

const sim::SceneModel& Scene() {
  static const std::unique_ptr<sim::SceneModel> scene = sim::SceneModel::LoadDefault();
  return *scene;
}

// A family of the repository's Table 1 suite by family name.
const scenario::Scenario& Family(scenario::Category category, const std::string& family) {
  static std::map<scenario::Category, std::vector<scenario::Scenario>> cache;
  auto it = cache.find(category);
  if (it == cache.end()) it = cache.emplace(category, scenario::LoadCategory(scenario::CategoryDir(category), Scene())).first;
  for (const auto& s : it->second) {
    if (s.family == family) return s;
  }
  throw std::runtime_error("no family " + family);
}

SubTask T(Action action, const std::string& object, const std::string& arm, const std::string& relation = "",
          const std::string& reference = "") {
  SubTask t;
  t.action = action;
  t.object = object;
  t.arm = *vocab::ParseArm(arm);
  if (!relation.empty()) t.relation = *vocab::ParseRelation(relation);
  if (!reference.empty()) t.reference = reference;
  return t;
}

// A world in the scenario's default layout.
struct World {
  explicit World(const scenario::Scenario& s) : state(Scene()) {
    state.ResetToReady();
    scenario::ApplyLayout(scenario::DefaultLayout(s, Scene()), Scene(), state);
  }
  void Put(const std::string& object, const Vec3& position) {
    state.SetObjectPose(*Scene().FindObject(object), position);
    state.Forward();
  }
  Vec3 At(const std::string& object) { return state.ObjectPose(*Scene().FindObject(object)).position; }
  sim::SceneState state;
};

// Shows `tasks` to the operator at Confirm Tasks with the table `world` (null: the default layout).
dialogue::OperatorAnswer Review(ScriptedOperator& op, const scenario::Scenario& s, const sim::SceneState* world,
                                const std::vector<SubTask>& tasks, int variant = 0) {
  dialogue::TaskReview review;
  review.instruction = s.instructions[static_cast<std::size_t>(variant)];
  review.tasks = tasks;
  review.world = world;
  return op.ReviewTasks(review);
}

bool Has(const std::string& text, const std::string& fragment) { return text.find(fragment) != std::string::npos; }

// True when `text` contains one of the phrases (lower case, as the phrase book writes them).
bool HasOneOf(const std::string& text, const std::vector<std::string>& phrases) {
  const std::string lower = Lower(text);
  return std::any_of(phrases.begin(), phrases.end(), [&](const std::string& p) { return Has(lower, Lower(p)); });
}

TEST(ScriptedOperatorTest, ApprovesACorrectPlanInEachCategory) {
  {
    const auto& s = Family(scenario::Category::kSingleArm, "red_on_blue");
    World w(s);
    ScriptedOperator op(Scene(), s, 1);
    const auto a = Review(op, s, &w.state, {T(Action::kPick, "red cube", "right"), T(Action::kPlace, "red cube", "right", "on_top", "blue cube")});
    EXPECT_TRUE(a.approved) << a.correction;
    EXPECT_TRUE(Review(op, s, &w.state, {T(Action::kMove, "red cube", "right", "on_top", "blue cube")}).approved);
  }
  {
    const auto& s = Family(scenario::Category::kCrossArm, "red_on_purple");
    World w(s);
    ScriptedOperator op(Scene(), s, 1);
    const auto a = Review(op, s, &w.state, {T(Action::kPick, "red cube", "right"), T(Action::kHandover, "red cube", "right"),
                                  T(Action::kPlace, "red cube", "left", "on_top", "purple cube"), T(Action::kReady, "red cube", "left")});
    EXPECT_TRUE(a.approved) << a.correction;
  }
  {
    const auto& s = Family(scenario::Category::kLongHorizon, "green_on_blue_then_left_of_purple");
    World w(s);
    ScriptedOperator op(Scene(), s, 1);
    const auto a = Review(op, s, &w.state, {T(Action::kPick, "green cube", "left"), T(Action::kHandover, "green cube", "left"),
                                  T(Action::kPlace, "green cube", "right", "on_top", "blue cube"),
                                  T(Action::kPick, "green cube", "right"), T(Action::kHandover, "green cube", "right"),
                                  T(Action::kPlace, "green cube", "left", "left_of", "purple cube")});
    EXPECT_TRUE(a.approved) << a.correction;
  }
  {
    const auto& s = Family(scenario::Category::kLongHorizon, "red_on_blue_then_green_on_red");
    ScriptedOperator op(Scene(), s, 1);  // no world: the default layout decides the reach
    const auto a = Review(op, s, nullptr, {T(Action::kMove, "red cube", "right", "on_top", "blue cube"),
                                  T(Action::kPick, "green cube", "left"), T(Action::kHandover, "green cube", "left"),
                                  T(Action::kPlace, "green cube", "right", "on_top", "red cube")});
    EXPECT_TRUE(a.approved) << a.correction;
  }
}

TEST(ScriptedOperatorTest, CorrectsBesideAgainstItsPreference) {
  const auto& s = Family(scenario::Category::kSingleArm, "red_beside_blue");  // beside = left_of
  ASSERT_EQ(s.preferences.beside, scenario::PredicateKind::kLeftOf);
  ScriptedOperator op(Scene(), s, 3);
  int variant = 0;
  while (!Has(s.instructions[static_cast<std::size_t>(variant)], "beside")) ++variant;
  const auto wrong = Review(op, s, nullptr, {T(Action::kMove, "red cube", "right", "right_of", "blue cube")}, variant);
  ASSERT_FALSE(wrong.approved);
  EXPECT_EQ(op.last_task_problems().front().kind, TaskProblemKind::kPreference);
  EXPECT_TRUE(Has(wrong.correction, "\"beside\"")) << wrong.correction;
  EXPECT_TRUE(HasOneOf(wrong.correction, Phrasebook::Default().Meanings(scenario::PredicateKind::kLeftOf))) << wrong.correction;
  std::cout << "beside: " << wrong.correction << "\n";
  EXPECT_TRUE(Review(op, s, nullptr, {T(Action::kMove, "red cube", "right", "left_of", "blue cube")}, variant).approved);
}

TEST(ScriptedOperatorTest, CorrectsTheRightArmReachingAcross) {
  const auto& s = Family(scenario::Category::kSingleArm, "green_on_purple");
  World w(s);
  ScriptedOperator op(Scene(), s, 5);
  const auto a = Review(op, s, &w.state, {T(Action::kPick, "green cube", "right"), T(Action::kPlace, "green cube", "right", "on_top", "purple cube")});
  ASSERT_FALSE(a.approved);
  EXPECT_EQ(op.last_task_problems().front().kind, TaskProblemKind::kUnreachable);
  EXPECT_TRUE(Has(a.correction, "right arm")) << a.correction;
  EXPECT_TRUE(Has(a.correction, "green cube")) << a.correction;
  std::cout << "reach: " << a.correction << "\n";
  // Reach follows the table as it is: with green moved to the right side, the right arm may take it.
  w.Put("green_cube", Vec3(0.60, -0.30, w.At("green_cube").z()));
  const auto b = Review(op, s, &w.state, {T(Action::kPick, "green cube", "right"), T(Action::kPlace, "green cube", "right", "on_top", "purple cube")});
  ASSERT_FALSE(b.approved);
  EXPECT_EQ(op.last_task_problems().front().kind, TaskProblemKind::kMissingHandover) << b.correction;
}

TEST(ScriptedOperatorTest, CorrectsACrossArmPlanWithoutHandover) {
  const auto& s = Family(scenario::Category::kCrossArm, "red_on_purple");
  World w(s);
  ScriptedOperator op(Scene(), s, 9);
  const auto a = Review(op, s, &w.state, {T(Action::kPick, "red cube", "right"), T(Action::kPlace, "red cube", "right", "on_top", "purple cube")});
  ASSERT_FALSE(a.approved);
  EXPECT_EQ(op.last_task_problems().front().kind, TaskProblemKind::kMissingHandover);
  EXPECT_TRUE(Has(a.correction, "red cube") || Has(a.correction, "purple cube")) << a.correction;
}

TEST(ScriptedOperatorTest, CorrectsALongHorizonPlanThatSkipsTheHandover) {
  const auto& s = Family(scenario::Category::kLongHorizon, "green_on_blue_then_left_of_purple");
  World w(s);
  ScriptedOperator op(Scene(), s, 11);
  const auto a = Review(op, s, &w.state, {T(Action::kPick, "green cube", "left"), T(Action::kPlace, "green cube", "left", "on_top", "blue cube"),
                                T(Action::kMove, "green cube", "right", "left_of", "purple cube")});
  ASSERT_FALSE(a.approved);
  const TaskProblem& p = op.last_task_problems().front();
  EXPECT_EQ(p.kind, TaskProblemKind::kMissingHandover);
  EXPECT_EQ(p.task, 1);
  EXPECT_EQ(p.arm, vocab::Arm::kLeft);
  std::cout << "long-horizon handover: " << a.correction << "\n";
  EXPECT_TRUE(Has(a.correction, "green cube")) << a.correction;
  EXPECT_TRUE(Has(a.correction, "hand") || Has(a.correction, "pass")) << a.correction;
}

TEST(ScriptedOperatorTest, CorrectsMissingStepsWrongObjectsAndReferences) {
  const auto& s = Family(scenario::Category::kLongHorizon, "red_on_blue_then_green_on_red");
  ScriptedOperator op(Scene(), s, 2);
  const auto missing = Review(op, s, nullptr, {T(Action::kMove, "red cube", "right", "on_top", "blue cube")});
  ASSERT_FALSE(missing.approved);
  EXPECT_EQ(op.last_task_problems().front().kind, TaskProblemKind::kMissingStep);
  EXPECT_TRUE(Has(missing.correction, "green cube")) << missing.correction;

  const auto& single = Family(scenario::Category::kSingleArm, "red_on_blue");
  ScriptedOperator op2(Scene(), single, 2);
  const auto object = Review(op2, single, nullptr, {T(Action::kMove, "blue cube", "right", "on_top", "red cube")});
  ASSERT_FALSE(object.approved);
  const auto reference = Review(op2, single, nullptr, {T(Action::kPick, "red cube", "right"), T(Action::kPlace, "red cube", "right", "left_of", "blue cube")});
  ASSERT_FALSE(reference.approved);
  EXPECT_EQ(op2.last_task_problems().front().kind, TaskProblemKind::kWrongRelation);
  EXPECT_TRUE(Has(reference.correction, "red cube")) << reference.correction;
  EXPECT_EQ(op2.last_task_problems().front().want, scenario::PredicateKind::kOnTop);
  const auto unknown = Review(op2, single, nullptr, {T(Action::kMove, "yellow cube", "right", "on_top", "blue cube")});
  ASSERT_FALSE(unknown.approved);
  EXPECT_EQ(op2.last_task_problems().front().kind, TaskProblemKind::kUnknownObject);
  EXPECT_TRUE(Has(unknown.correction, "yellow cube")) << unknown.correction;
  const auto empty = Review(op2, single, nullptr, {});
  EXPECT_FALSE(empty.approved);
  EXPECT_TRUE(Has(empty.correction, "red cube") && Has(empty.correction, "blue cube")) << empty.correction;
}

TEST(ScriptedOperatorTest, SameSeedSameWordsDifferentSeedsVary) {
  const auto& s = Family(scenario::Category::kCrossArm, "red_on_purple");
  const std::vector<SubTask> wrong = {T(Action::kMove, "red cube", "right", "on_top", "purple cube")};
  auto words = [&](std::uint64_t seed) {
    ScriptedOperator op(Scene(), s, seed);
    std::vector<std::string> out;
    for (int i = 0; i < 4; ++i) out.push_back(Review(op, s, nullptr, wrong).correction);
    return out;
  };
  EXPECT_EQ(words(7), words(7));
  std::set<std::string> distinct;
  for (std::uint64_t seed = 0; seed < 10; ++seed) distinct.insert(words(seed)[0]);
  EXPECT_GE(distinct.size(), 2u) << "templates vary across seeds";
  for (const auto& d : distinct) std::cout << "handover variant: " << d << "\n";
  EXPECT_NE(ScriptedOperator(Scene(), s, 7).Describe().find("seed 7"), std::string::npos);
}

TEST(ScriptedOperatorTest, ReviewPosesApprovesAHeldGoalAndMeasuresAMiss) {
  const auto& s = Family(scenario::Category::kSingleArm, "red_on_blue");
  World w(s);
  const Vec3 blue = w.At("blue_cube");
  ScriptedOperator op(Scene(), s, 4);
  dialogue::PoseReview review;
  review.world = &w.state;
  w.Put("red_cube", blue + Vec3(0, 0, 0.05));
  EXPECT_TRUE(op.ReviewPoses(review).approved);
  w.Put("red_cube", blue + Vec3(-0.03, 0, 0.05));  // 3 cm towards the arms
  const auto miss = op.ReviewPoses(review);
  ASSERT_FALSE(miss.approved);
  EXPECT_TRUE(Has(miss.correction, "3.0 cm") || Has(miss.correction, "off centre")) << miss.correction;
  EXPECT_LT(op.last_pose_problems().front().offset.x(), -0.025);  // towards the arms
  std::cout << "miss: " << miss.correction << "\n";
  EXPECT_EQ(op.last_pose_problems().front().kind, PoseProblemKind::kMissedOnTop);
  EXPECT_NEAR(op.last_pose_problems().front().distance, 0.03, 1e-3);
  // Dropped during execution: the operator says so.
  w.Put("red_cube", Vec3(0.45, -0.35, w.At("blue_cube").z()));
  motion::ExecutionReport report;
  report.dropped_objects = {*Scene().FindObject("red_cube")};
  review.execution = report;
  const auto dropped = op.ReviewPoses(review);
  ASSERT_FALSE(dropped.approved);
  EXPECT_EQ(op.last_pose_problems().front().kind, PoseProblemKind::kDropped);
  EXPECT_TRUE(Has(dropped.correction, "red cube")) << dropped.correction;
  std::cout << "dropped: " << dropped.correction << "\n";
}

TEST(ScriptedOperatorTest, ADroppedCubeOfAnEarlierStepIsAskedForAgainEvenWhenTheEndLooksRight) {
  const auto& s = Family(scenario::Category::kLongHorizon, "purple_on_red_then_in_front_of_blue");
  World w(s);
  // The end state of the family: the purple cube 9 cm in front of the blue cube, on the table.
  w.Put("purple_cube", w.At("blue_cube") + Vec3(0.09, 0, 0));
  ScriptedOperator op(Scene(), s, 4);
  dialogue::PoseReview review;
  review.world = &w.state;
  EXPECT_TRUE(op.ReviewPoses(review).approved);  // no drop seen: the end state is what counts
  review.execution.dropped_objects = {*Scene().FindObject("purple_cube")};
  const auto again = op.ReviewPoses(review);
  ASSERT_FALSE(again.approved);
  EXPECT_EQ(op.last_pose_problems().front().kind, PoseProblemKind::kStepUndone);
  EXPECT_TRUE(Has(again.correction, "purple cube") && Has(again.correction, "red cube")) << again.correction;
}

TEST(ScriptedOperatorTest, ReviewPosesSaysWrongSideAndDistanceForBeside) {
  const auto& s = Family(scenario::Category::kSingleArm, "red_beside_blue");  // beside = left_of, 9 cm
  World w(s);
  const Vec3 blue = w.At("blue_cube");
  ScriptedOperator op(Scene(), s, 4);
  dialogue::PoseReview review;
  review.world = &w.state;
  w.Put("red_cube", blue + Vec3(0, 0.09, 0));
  EXPECT_TRUE(op.ReviewPoses(review).approved) << op.ReviewPoses(review).correction;
  w.Put("red_cube", blue + Vec3(0, -0.09, 0));
  const auto side = op.ReviewPoses(review);
  ASSERT_FALSE(side.approved);
  EXPECT_EQ(op.last_pose_problems().front().kind, PoseProblemKind::kWrongSide);
  EXPECT_TRUE(Has(side.correction, "blue cube")) << side.correction;
  std::cout << "side: " << side.correction << "\n";
  w.Put("red_cube", blue + Vec3(0, 0.25, 0));
  const auto far = op.ReviewPoses(review);
  ASSERT_FALSE(far.approved);
  EXPECT_EQ(op.last_pose_problems().front().kind, PoseProblemKind::kTooFar);
  EXPECT_TRUE(Has(far.correction, "red cube")) << far.correction;
  EXPECT_NEAR(op.last_pose_problems().front().distance, 0.25 - 0.14, 0.005);
  dialogue::PoseReview blind;
  EXPECT_FALSE(op.ReviewPoses(blind).approved);
}

}  // namespace
}  // namespace kecra::operators

namespace kecra::operators {
namespace {

// The phrase book (assets/operator/phrases.yaml): at least six wordings of every message, filled
// templates never keep a brace, and a bad file is refused naming the key.
TEST(PhrasebookTest, EveryMessageHasSixWordingsAndFillsCleanly) {
  const Phrasebook& book = Phrasebook::Default();
  for (const auto& [kind, templates] : book.kinds()) {
    const bool piece = kind.rfind("where_", 0) == 0 || kind == "reach_handover_hint";
    EXPECT_GE(templates.size(), piece ? 4u : 6u) << kind;
    for (const std::string& t : templates) {
      const std::string filled = FillTemplate(t, {{"object", "red cube"}, {"arm", "left"}, {"other", "right"}, {"reference", "blue cube"},
                                                  {"got", "to the right of it"}, {"want", "on top of"}, {"word", "\"beside\""},
                                                  {"meaning", "on its left"}, {"n", "2"}, {"target", "on top of the blue cube"},
                                                  {"step", "the red cube on the blue cube"}, {"step_verb", "put the red cube on the blue cube"},
                                                  {"goal", "the red cube on top of the blue cube"}, {"o", "red cube"}, {"r", "blue cube"},
                                                  {"d", "2.5"}, {"where", "2.5 cm to the left"}, {"rel", "left of"}, {"opp", "right of"},
                                                  {"along", "4.0"}, {"away", "12.0"}, {"deg", "80"}});
      EXPECT_EQ(filled.find('{'), std::string::npos) << kind << ": " << filled;
      EXPECT_TRUE(piece || filled[0] == '"' || std::isupper(static_cast<unsigned char>(filled[0]))) << filled;
    }
  }
  for (const char* kind : {"approve_tasks", "wrong_relation", "wrong_object", "unreachable", "missing_handover", "step_to_do",
                           "missed_on_top_offset", "dropped", "approve_result"}) {
    EXPECT_TRUE(book.kinds().count(kind)) << kind;
  }
  const auto dir = std::filesystem::temp_directory_path() / ("kecra_phrases_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {  // the real file with one template using a placeholder its kind does not have
    std::ifstream in(AssetPath("operator/phrases.yaml"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string first = "approve_tasks:\n  - \"";
    ASSERT_NE(text.find(first), std::string::npos);
    text.insert(text.find(first) + first.size(), "{colour} ");
    std::ofstream(dir / "bad.yaml") << text;
  }
  try {
    Phrasebook::Load(dir / "bad.yaml");
    FAIL() << "no exception";
  } catch (const kecra::InputError& e) {
    EXPECT_TRUE(Has(e.what(), "approve_tasks")) << e.what();
    EXPECT_TRUE(Has(e.what(), "{colour}")) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kecra::operators
