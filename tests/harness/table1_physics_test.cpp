// Every Table 1 goal is satisfiable: a hand-written plan, derived from the family's steps (or
// goal) and the operator's preferences by a small symbolic solver, reaches it in physics on the
// layout of the family's first trial. Slip families run with their slip and re-plan what the slip
// undid, as an operator's "pick it up again" would make the agent do. The slips come from the
// harness's conversion, the one every trial uses.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>

#include "kecra/harness/cell.hpp"
#include "kecra/harness/step_monitor.hpp"
#include "kecra/motion/executor.hpp"
#include "kecra/scenario/predicates.hpp"
#include "kecra/scenario/table1.hpp"
#include "plan_helpers.hpp"

namespace kecra::scenario {
namespace {

using motion::Pose;
using sim::ArmSide;
using namespace kecra::testing;

const Vec3 kHandover(0.35, 0.0, 1.15);  // world, m: between the arms, above the table
constexpr std::uint64_t kSuiteSeed = 20260101;

class Table1PhysicsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = sim::SceneModel::LoadDefault().release(); }
  static void TearDownTestSuite() {
    delete scene_;
    scene_ = nullptr;
  }

  Vec3 Position(sim::SceneState& state, const std::string& name) const {
    return state.ObjectPose(*scene_->FindObject(name)).position;
  }

  // World-frame centre (m) where `p.objects[0]` must go for `p` to hold, from the current state.
  Vec3 Target(sim::SceneState& state, const Predicate& p, const Preferences& prefs) const {
    const Vec3 ref = Position(state, p.reference);
    if (p.kind == PredicateKind::kOnTop) return kecra::testing::OnTop(ref);
    const double d = std::clamp(prefs.next_to_distance, p.min + 0.005, p.max - 0.005);
    Vec3 target = ref + d * WorldDirection(p.kind);
    target.z() = RestingZ(*scene_, *scene_->FindObject(p.objects[0])) + 0.002;
    return target;
  }

  // Picks the object with the arm that reaches it and places it at `target`, through a
  // handover when the target lies on the other arm's side.
  std::vector<Pose> MovePlan(sim::SceneState& state, const std::string& object, const Vec3& target) const {
    const Vec3 from = Position(state, object);
    const auto pick_arm = ReachingArm(from.x(), from.y());
    const auto place_arm = ReachingArm(target.x(), target.y());
    EXPECT_TRUE(pick_arm && place_arm) << object << " at " << from.transpose() << " -> " << target.transpose();
    std::vector<Pose> poses;
    if (!pick_arm || !place_arm) return poses;
    if (*pick_arm == *place_arm) {
      AppendPick(poses, *scene_, *pick_arm, from);
    } else {
      AppendHandover(poses, *scene_, *pick_arm, from, kHandover);
    }
    AppendPlace(poses, *scene_, *place_arm, target);
    return poses;
  }

  struct Outcome {
    GoalResult goal;
    bool steps_in_order = true;  // the step monitor saw every step done, in order
    std::string steps;           // the monitor's verdicts, one per line
    bool Judged() const { return goal.all_hold && steps_in_order; }
  };

  // Runs the family's hand-written plan on a drawn layout (without its first step when
  // `skip_first_step`), watched by the harness's step monitor at every executor frame.
  Outcome Run(const Scenario& s, std::uint64_t layout_seed, int* moves, bool skip_first_step = false) {
    sim::SceneState state(*scene_);
    state.ResetToReady();
    ApplyLayout(SampleLayout(s, *scene_, layout_seed), *scene_, state);
    state.StepFor(0.3);
    harness::StepMonitor monitor(s, *scene_);
    motion::ExecutorOptions options;
    options.on_frame = [&monitor](const sim::SceneState& world) { monitor.Observe(world); };
    motion::Executor executor(*scene_, options);
    const std::vector<motion::SlipEvent> slips = harness::SlipsOf(s, *scene_);
    std::vector<Predicate> relations = RequiredRelations(s);
    if (skip_first_step && !relations.empty()) relations.erase(relations.begin());
    for (std::size_t i = 0; i < relations.size(); ++i) {
      const Predicate& p = relations[i];
      for (int attempt = 0; attempt < 3; ++attempt) {
        if (EvaluatePredicate(p, *scene_, state).holds) break;
        const auto poses = MovePlan(state, p.objects[0], Target(state, p, s.preferences));
        const auto report = executor.Execute(state, poses, i == 0 && attempt == 0 ? slips : std::vector<motion::SlipEvent>{});
        EXPECT_TRUE(report.ok()) << s.name << ": " << report.Summary();
        state.StepFor(0.3);
        ++*moves;
        if (!report.dropped_objects.empty() && !slips.empty()) {
          std::cout << s.name << ": slip dropped " << p.objects[0] << ", picking it up again\n";
        }
      }
    }
    state.StepFor(0.3);
    monitor.Observe(state);
    Outcome out{EvaluateGoal(s.goal, *scene_, state), monitor.AllDone(), ""};
    for (const auto& verdict : monitor.Verdicts()) out.steps += verdict.predicate + ": " + verdict.reason + "\n";
    return out;
  }

  // Every family on the drawn layouts of its first two trials; a multi-step family must also
  // fail when its first step is skipped.
  void RunCategory(Category category) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Scenario> families = LoadCategory(CategoryDir(category), *scene_);
    const int count = static_cast<int>(families.size());
    int reached = 0, runs = 0, moves = 0, skipped_failed = 0, with_steps = 0;
    for (int index = 0; index < 2 * count; ++index) {
      const TrialSpec trial = SelectTrial(families, index, kSuiteSeed);
      const Outcome in_order = Run(*trial.scenario, trial.layout_seed, &moves);
      EXPECT_TRUE(in_order.Judged()) << trial.label << ":\n" << in_order.goal.Summary() << in_order.steps;
      reached += in_order.Judged();
      ++runs;
      if (!trial.scenario->steps.empty() && index < count) {
        ++with_steps;
        const Outcome skipped = Run(*trial.scenario, trial.layout_seed, &moves, true);
        EXPECT_FALSE(skipped.Judged()) << trial.label << " passed with its first step skipped:\n" << skipped.steps;
        EXPECT_FALSE(skipped.steps_in_order) << trial.label << ":\n" << skipped.steps;
        skipped_failed += !skipped.Judged();
      }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << CategoryName(category) << ": " << reached << "/" << runs << " goals reached on drawn layouts, " << skipped_failed
              << "/" << with_steps << " multi-step families fail with their first step skipped, " << moves << " moves, "
              << seconds << " s\n";
  }

  static sim::SceneModel* scene_;
};

sim::SceneModel* Table1PhysicsTest::scene_ = nullptr;

TEST_F(Table1PhysicsTest, SingleArmGoalsAreReachable) { RunCategory(Category::kSingleArm); }
TEST_F(Table1PhysicsTest, CrossArmGoalsAreReachable) { RunCategory(Category::kCrossArm); }
TEST_F(Table1PhysicsTest, LongHorizonGoalsAreReachable) { RunCategory(Category::kLongHorizon); }

}  // namespace
}  // namespace kecra::scenario
