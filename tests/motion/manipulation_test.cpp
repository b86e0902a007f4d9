// Pick-and-place, handover and long sequences in physics over seeded layouts: cubes are held by
// friction between the pads, never welded.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "kecra/core/stable_hash.hpp"
#include "kecra/motion/executor.hpp"
#include "plan_helpers.hpp"

namespace kecra::motion {
namespace {

using sim::ArmSide;
using namespace kecra::testing;

constexpr int kLayouts = 20;
const Vec3 kHandover(0.35, 0.0, 1.15);

// A cube counts as on top of another when its centre is within 1.5 cm of the lower cube's top
// centre horizontally and its height above it is one cube edge within 5 mm.
bool OnTopOf(const sim::SceneState& state, int upper, int lower) {
  const Vec3 a = state.ObjectPose(upper).position, b = state.ObjectPose(lower).position;
  return (a - b).head<2>().norm() < 0.015 && std::abs(a.z() - b.z() - kCube) < 0.005;
}

class ManipulationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = sim::SceneModel::LoadDefault();
    state_ = std::make_unique<sim::SceneState>(*scene_);
    executor_ = std::make_unique<Executor>(*scene_);
  }

  int Object(const char* name) const { return *scene_->FindObject(name); }

  // Default layout with every cube moved by up to ±3 cm in x and y (seeded), then settled.
  void RandomLayout(const std::string& label, int layout) {
    state_->ResetToReady();
    std::mt19937_64 rng(SeedFor(20261213, label + "/" + std::to_string(layout)));
    std::uniform_real_distribution<double> jitter(-0.03, 0.03);
    for (const char* name : {"red_cube", "blue_cube", "green_cube", "purple_cube"}) {
      const Vec3 p = state_->ObjectPose(Object(name)).position;
      state_->SetObjectPose(Object(name), p + Vec3(jitter(rng), jitter(rng), 0));
    }
    state_->StepFor(0.3);
  }

  Vec3 Position(const char* name) const { return state_->ObjectPose(Object(name)).position; }

  std::unique_ptr<sim::SceneModel> scene_;
  std::unique_ptr<sim::SceneState> state_;
  std::unique_ptr<Executor> executor_;
};

struct PickPlaceCase {
  ArmSide arm;
  const char* object;
  const char* target;
};

class PickPlaceTest : public ManipulationTest, public ::testing::WithParamInterface<PickPlaceCase> {};

TEST_P(PickPlaceTest, EachArmStacksEachOfItsCubes) {
  const PickPlaceCase c = GetParam();
  int successes = 0;
  for (int layout = 0; layout < kLayouts; ++layout) {
    RandomLayout(std::string(c.object) + "-on-" + c.target, layout);
    std::vector<Pose> poses;
    AppendPick(poses, *scene_, c.arm, Position(c.object));
    AppendPlace(poses, *scene_, c.arm, OnTop(Position(c.target)));
    const ExecutionReport report = executor_->Execute(*state_, poses);
    EXPECT_TRUE(report.ok()) << report.Summary();
    EXPECT_TRUE(report.dropped_objects.empty()) << report.Summary();
    state_->StepFor(0.5);
    successes += report.ok() && OnTopOf(*state_, Object(c.object), Object(c.target));
  }
  EXPECT_GE(successes, 19) << c.object << " onto " << c.target;  // ≥ 95 %
  std::cout << c.object << " onto " << c.target << ": " << successes << "/" << kLayouts << "\n";
}

INSTANTIATE_TEST_SUITE_P(Cases, PickPlaceTest,
                         ::testing::Values(PickPlaceCase{ArmSide::kRight, "red_cube", "blue_cube"},
                                           PickPlaceCase{ArmSide::kRight, "blue_cube", "red_cube"},
                                           PickPlaceCase{ArmSide::kLeft, "green_cube", "purple_cube"},
                                           PickPlaceCase{ArmSide::kLeft, "purple_cube", "green_cube"}),
                         [](const ::testing::TestParamInfo<PickPlaceCase>& case_info) {
                           return std::string(case_info.param.object) + "_onto_" + case_info.param.target;
                         });

TEST_F(ManipulationTest, HandoverRightToLeftThenPlaceOnPurple) {
  int successes = 0;
  for (int layout = 0; layout < kLayouts; ++layout) {
    RandomLayout("handover", layout);
    std::vector<Pose> poses;
    AppendHandover(poses, *scene_, ArmSide::kRight, Position("red_cube"), kHandover);
    AppendPlace(poses, *scene_, ArmSide::kLeft, OnTop(Position("purple_cube")));
    const ExecutionReport report = executor_->Execute(*state_, poses);
    EXPECT_TRUE(report.ok()) << report.Summary();
    state_->StepFor(0.5);
    successes += report.ok() && report.dropped_objects.empty() &&
                 OnTopOf(*state_, Object("red_cube"), Object("purple_cube"));
  }
  EXPECT_GE(successes, 18);  // ≥ 90 %
  std::cout << "handover: " << successes << "/" << kLayouts << "\n";
}

TEST_F(ManipulationTest, LongSequenceStackViaHandoverThenMoveLeftOfPurple) {
  int successes = 0;
  for (int layout = 0; layout < kLayouts; ++layout) {
    RandomLayout("long", layout);
    // Step 1: green (left side) onto blue (right side) through a left-to-right handover.
    std::vector<Pose> first;
    AppendHandover(first, *scene_, ArmSide::kLeft, Position("green_cube"), kHandover);
    AppendPlace(first, *scene_, ArmSide::kRight, OnTop(Position("blue_cube")));
    const ExecutionReport one = executor_->Execute(*state_, first);
    EXPECT_TRUE(one.ok()) << one.Summary();
    state_->StepFor(0.3);
    const bool stacked = OnTopOf(*state_, Object("green_cube"), Object("blue_cube"));
    // Step 2, planned from where step 1 left green: back through a handover to the left of purple.
    std::vector<Pose> second;
    AppendHandover(second, *scene_, ArmSide::kRight, Position("green_cube"), kHandover);
    const Vec3 left_of_purple = Position("purple_cube") + Vec3(0, 0.09, 0.002);
    AppendPlace(second, *scene_, ArmSide::kLeft, left_of_purple);
    const ExecutionReport two = executor_->Execute(*state_, second);
    EXPECT_TRUE(two.ok()) << two.Summary();
    state_->StepFor(0.5);
    const Vec3 green = Position("green_cube"), purple = Position("purple_cube");
    const bool left_of = green.y() - purple.y() > 0.06 && green.y() - purple.y() < 0.12 &&
                         std::abs(green.x() - purple.x()) < 0.02 && std::abs(green.z() - purple.z()) < 0.005;
    successes += one.ok() && two.ok() && stacked && left_of;
  }
  EXPECT_GE(successes, 17);  // ≥ 85 %
  std::cout << "long sequence: " << successes << "/" << kLayouts << "\n";
}

TEST_F(ManipulationTest, ScheduledSlipDropsTheCubeAndIsDetected) {
  RandomLayout("slip", 0);
  std::vector<Pose> poses;
  AppendPick(poses, *scene_, ArmSide::kRight, Position("red_cube"));
  AppendPlace(poses, *scene_, ArmSide::kRight, OnTop(Position("blue_cube")));
  SlipEvent slip;
  slip.object = Object("red_cube");
  slip.during_pose = 2;  // while lifting it
  const ExecutionReport report = executor_->Execute(*state_, poses, {slip});
  EXPECT_TRUE(report.ok()) << report.Summary();
  ASSERT_EQ(report.dropped_objects.size(), 1u) << report.Summary();
  EXPECT_EQ(report.dropped_objects[0], Object("red_cube"));
  state_->StepFor(0.5);
  EXPECT_FALSE(OnTopOf(*state_, Object("red_cube"), Object("blue_cube")))
      << report.Summary() << Position("red_cube").transpose() << " / " << Position("blue_cube").transpose();
}

TEST_F(ManipulationTest, GraspIsByFrictionNotByWelding) {
  // MuJoCo's weld equalities are the only way to glue bodies; the scene has only the finger couplings.
  const mjModel* m = scene_->mj();
  for (int e = 0; e < m->neq; ++e) EXPECT_EQ(m->eq_type[e], mjEQ_JOINT);
  // A 1 kg cube gripped with a fifth of the grip force slips out (Coulomb: μ·2F < m·g).
  RandomLayout("weak", 0);
  std::vector<Pose> poses;
  AppendPick(poses, *scene_, ArmSide::kRight, Position("red_cube"));
  const ExecutionReport first = executor_->Execute(*state_, {poses[0], poses[1]});
  ASSERT_TRUE(first.ok()) << first.Summary();
  sim::SceneModel& mutable_scene = const_cast<sim::SceneModel&>(*scene_);  // test-only tweak of limits
  mjModel* mm = const_cast<mjModel*>(mutable_scene.mj());
  for (int f : scene_->arm(ArmSide::kRight).finger_actuators) mm->actuator_forcerange[2 * f] = -4, mm->actuator_forcerange[2 * f + 1] = 4;
  const ExecutionReport lift = executor_->Execute(*state_, {poses[2]});
  EXPECT_EQ(lift.dropped_objects.size(), 1u) << lift.Summary();
}

}  // namespace
}  // namespace kecra::motion
