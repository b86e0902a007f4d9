#include "kecra/scenario/predicates.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kecra/scenario/scenario.hpp"

namespace kecra::scenario {
namespace {

constexpr double kCubeZ = 1.04;   // centre of a cube resting on the table, m
constexpr double kEdge = 0.05;    // cube edge, m
constexpr double kEps = 0.0005;   // how far inside / outside a boundary the tests go, m

const sim::SceneModel& Scene() {
  static const std::unique_ptr<sim::SceneModel> scene = sim::SceneModel::LoadDefault();
  return *scene;
}

class PredicatesTest : public ::testing::Test {
 protected:
  PredicatesTest() : state_(Scene()) { state_.ResetToReady(); }

  int Id(const char* name) const { return *Scene().FindObject(name); }
  void Put(const char* name, const Vec3& p, const Quat& q = Quat::Identity()) {
    state_.SetObjectPose(Id(name), p, q);
    state_.Forward();
  }
  void ExpectReason(const PredicateResult& r, const std::vector<std::string>& fragments) {
    for (const std::string& f : fragments) EXPECT_NE(r.reason.find(f), std::string::npos) << "'" << f << "' not in: " << r.reason;
  }
  Predicate Directed(PredicateKind kind, Frame frame, double min, double max, double lateral) {
    Predicate p;
    p.kind = kind;
    p.objects = {"green_cube"};
    p.reference = "purple_cube";
    p.frame = frame;
    p.min = min;
    p.max = max;
    p.lateral_tolerance = lateral;
    return p;
  }
  // Places green at purple + offset (world, m) and evaluates.
  PredicateResult Offset(const Predicate& p, const Vec3& offset) {
    const Vec3 purple(0.5, 0.4, kCubeZ);
    Put("purple_cube", purple);
    Put("green_cube", purple + offset);
    return EvaluatePredicate(p, Scene(), state_);
  }

  sim::SceneState state_;
};

TEST_F(PredicatesTest, OnTopHorizontalToleranceBoundary) {
  const Vec3 blue(0.6, -0.4, kCubeZ);
  Put("blue_cube", blue);
  Put("red_cube", blue + Vec3(0.015 - kEps, 0, kEdge));
  EXPECT_TRUE(OnTop(Scene(), state_, Id("red_cube"), Id("blue_cube"), 0.015, 0.015).holds);
  Put("red_cube", blue + Vec3(0.0, 0.015 + kEps + 0.001, kEdge));
  const PredicateResult r = OnTop(Scene(), state_, Id("red_cube"), Id("blue_cube"), 0.015, 0.015);
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"red cube is 1.7 cm from blue cube's top centre, tolerance 1.5 cm", "0.0 cm above"});
  // Diagonal offsets count by their horizontal length.
  Put("red_cube", blue + Vec3(0.011, 0.011, kEdge));  // 1.56 cm
  EXPECT_FALSE(OnTop(Scene(), state_, Id("red_cube"), Id("blue_cube"), 0.015, 0.015).holds);
}

TEST_F(PredicatesTest, OnTopVerticalToleranceBoundary) {
  const Vec3 blue(0.6, -0.4, kCubeZ);
  Put("blue_cube", blue);
  Put("red_cube", blue + Vec3(0, 0, kEdge + 0.01 - kEps));
  EXPECT_TRUE(OnTop(Scene(), state_, Id("red_cube"), Id("blue_cube"), 0.015, 0.01).holds);
  Put("red_cube", blue + Vec3(0, 0, kEdge + 0.012));
  PredicateResult r = OnTop(Scene(), state_, Id("red_cube"), Id("blue_cube"), 0.015, 0.01);
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"its bottom is 1.2 cm above blue cube's top, tolerance 1.0 cm"});
  // Side by side on the table: 5 cm below the top.
  Put("red_cube", blue + Vec3(0.0, 0.0, 0.0));
  r = OnTop(Scene(), state_, Id("red_cube"), Id("blue_cube"), 0.015, 0.01);
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"5.0 cm below"});
}

TEST_F(PredicatesTest, LeftOfInTheWorldFrameDistanceAndLateralBoundaries) {
  const Predicate p = Directed(PredicateKind::kLeftOf, Frame::kWorld, 0.04, 0.15, 0.05);
  EXPECT_TRUE(Offset(p, Vec3(0, 0.04 + kEps, 0)).holds);
  PredicateResult r = Offset(p, Vec3(0, 0.038, 0));
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"green cube is 3.8 cm left of purple cube in the world frame, wanted 4.0 to 15.0 cm left of"});
  EXPECT_TRUE(Offset(p, Vec3(0, 0.15 - kEps, 0)).holds);
  EXPECT_FALSE(Offset(p, Vec3(0, 0.15 + kEps, 0)).holds);
  EXPECT_TRUE(Offset(p, Vec3(0.05 - kEps, 0.08, 0)).holds);
  r = Offset(p, Vec3(-0.052, 0.08, 0));
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"5.2 cm off to the side, lateral tolerance 5.0 cm"});
  // The opposite side is negative distance.
  r = Offset(p, Vec3(0, -0.08, 0));
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"8.0 cm right of (not left of)"});
}

TEST_F(PredicatesTest, OtherWorldDirections) {
  const Predicate right = Directed(PredicateKind::kRightOf, Frame::kWorld, 0.04, 0.15, 0.05);
  EXPECT_TRUE(Offset(right, Vec3(0, -0.04 - kEps, 0)).holds);
  EXPECT_FALSE(Offset(right, Vec3(0, -0.04 + kEps, 0)).holds);
  EXPECT_FALSE(Offset(right, Vec3(0, 0.08, 0)).holds);
  const Predicate front = Directed(PredicateKind::kInFrontOf, Frame::kWorld, 0.04, 0.15, 0.05);
  EXPECT_TRUE(Offset(front, Vec3(0.15 - kEps, 0, 0)).holds);  // +x: away from the arms
  EXPECT_FALSE(Offset(front, Vec3(0.15 + kEps, 0, 0)).holds);
  EXPECT_FALSE(Offset(front, Vec3(0.08, 0.05 + kEps, 0)).holds);
  EXPECT_TRUE(Offset(front, Vec3(0.08, 0.05 - kEps, 0)).holds);
  const Predicate behind = Directed(PredicateKind::kBehind, Frame::kWorld, 0.04, 0.15, 0.05);
  EXPECT_TRUE(Offset(behind, Vec3(-0.04 - kEps, 0, 0)).holds);
  EXPECT_FALSE(Offset(behind, Vec3(-0.04 + kEps, 0, 0)).holds);
  const PredicateResult r = Offset(behind, Vec3(0.08, 0, 0));
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"8.0 cm in front of (not behind) purple cube in the world frame"});
}

TEST_F(PredicatesTest, CameraFrameIsMirroredBecauseTheCameraFacesTheArms) {
  // The camera at x = 1.5 looks back along -x: image left is world -y, "in front" is toward it (+x).
  const Predicate left = Directed(PredicateKind::kLeftOf, Frame::kCamera, 0.04, 0.15, 0.05);
  EXPECT_TRUE(Offset(left, Vec3(0, -0.04 - kEps, 0)).holds);
  EXPECT_FALSE(Offset(left, Vec3(0, -0.04 + kEps, 0)).holds);
  PredicateResult r = Offset(left, Vec3(0, 0.08, 0));  // world left is camera right
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"8.0 cm right of (not left of) purple cube in the camera frame"});
  EXPECT_TRUE(Offset(left, Vec3(0.05 - kEps, -0.08, 0)).holds);
  EXPECT_FALSE(Offset(left, Vec3(0.05 + kEps, -0.08, 0)).holds);
  const Predicate right = Directed(PredicateKind::kRightOf, Frame::kCamera, 0.04, 0.15, 0.05);
  EXPECT_TRUE(Offset(right, Vec3(0, 0.15 - kEps, 0)).holds);
  EXPECT_FALSE(Offset(right, Vec3(0, 0.15 + kEps, 0)).holds);
  const Predicate front = Directed(PredicateKind::kInFrontOf, Frame::kCamera, 0.04, 0.15, 0.05);
  EXPECT_TRUE(Offset(front, Vec3(0.04 + kEps, 0, 0)).holds);
  EXPECT_FALSE(Offset(front, Vec3(-0.08, 0, 0)).holds);
  const Predicate behind = Directed(PredicateKind::kBehind, Frame::kCamera, 0.04, 0.15, 0.05);
  EXPECT_TRUE(Offset(behind, Vec3(-0.04 - kEps, 0, 0)).holds);
  EXPECT_FALSE(Offset(behind, Vec3(-0.04 + kEps, 0, 0)).holds);
}

TEST_F(PredicatesTest, ArmFramesFaceForwardLikeTheWorld) {
  for (Frame frame : {Frame::kLeftArm, Frame::kRightArm}) {
    SCOPED_TRACE(FrameName(frame));
    const Predicate left = Directed(PredicateKind::kLeftOf, frame, 0.04, 0.15, 0.05);
    EXPECT_TRUE(Offset(left, Vec3(0, 0.04 + kEps, 0)).holds);
    EXPECT_FALSE(Offset(left, Vec3(0, 0.04 - kEps, 0)).holds);
    const Predicate front = Directed(PredicateKind::kInFrontOf, frame, 0.04, 0.15, 0.05);
    EXPECT_TRUE(Offset(front, Vec3(0.06, 0, 0)).holds);
    EXPECT_FALSE(Offset(front, Vec3(-0.06, 0, 0)).holds);
    const PredicateResult r = Offset(front, Vec3(0.06, 0.052, 0));
    EXPECT_FALSE(r.holds);
    ExpectReason(r, {std::string("in the ") + FrameName(frame) + " frame", "5.2 cm off to the side"});
  }
}

TEST_F(PredicatesTest, AtToleranceBoundary) {
  const Vec3 target(0.5, 0.0, kCubeZ);
  Put("red_cube", target + Vec3(0.012, 0.0, 0.016 - kEps));  // 1.97 cm
  EXPECT_TRUE(At(Scene(), state_, Id("red_cube"), target, 0.02).holds);
  Put("red_cube", target + Vec3(0.0, -0.021, 0.0));
  const PredicateResult r = At(Scene(), state_, Id("red_cube"), target, 0.02);
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"red cube is 2.1 cm from (50.0, 0.0, 104.0) cm, tolerance 2.0 cm"});
}

TEST_F(PredicatesTest, StackedNeedsEveryLevel) {
  const Vec3 blue(0.5, 0.0, kCubeZ);
  Put("blue_cube", blue);
  Put("red_cube", blue + Vec3(0.01, 0, kEdge));
  Put("green_cube", blue + Vec3(0.01 + 0.015 - kEps, 0, 2 * kEdge));
  const std::vector<int> stack = {Id("blue_cube"), Id("red_cube"), Id("green_cube")};
  EXPECT_TRUE(Stacked(Scene(), state_, stack, 0.015, 0.015).holds);
  Put("green_cube", blue + Vec3(0.01 + 0.017, 0, 2 * kEdge));
  const PredicateResult r = Stacked(Scene(), state_, stack, 0.015, 0.015);
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"NOT stacked: green cube is 1.7 cm from red cube's top centre, tolerance 1.5 cm"});
  // Wrong order fails.
  Put("green_cube", blue + Vec3(0.01, 0, 2 * kEdge));
  EXPECT_FALSE(Stacked(Scene(), state_, {Id("red_cube"), Id("blue_cube"), Id("green_cube")}, 0.015, 0.015).holds);
}

TEST_F(PredicatesTest, UprightToleranceBoundary) {
  const double tol = 10.0 * M_PI / 180.0;
  Put("red_cube", Vec3(0.5, 0, kCubeZ + 0.01), Quat(Eigen::AngleAxisd(tol - 0.002, Vec3::UnitX())));
  EXPECT_TRUE(Upright(Scene(), state_, Id("red_cube"), tol).holds);
  Put("red_cube", Vec3(0.5, 0, kCubeZ + 0.01), Quat(Eigen::AngleAxisd(tol + 0.002, Vec3(1, 1, 0).normalized())));
  const PredicateResult r = Upright(Scene(), state_, Id("red_cube"), tol);
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"red cube is tilted 10.1 deg from upright, tolerance 10.0 deg"});
  // Yaw alone is upright.
  Put("red_cube", Vec3(0.5, 0, kCubeZ), Quat(Eigen::AngleAxisd(1.0, Vec3::UnitZ())));
  EXPECT_TRUE(Upright(Scene(), state_, Id("red_cube"), tol).holds);
}

TEST_F(PredicatesTest, OnTableBoundaries) {
  Put("red_cube", Vec3(0.5, 0, kCubeZ + 0.01 - kEps));
  EXPECT_TRUE(OnTable(Scene(), state_, Id("red_cube"), 0.01).holds);
  Put("red_cube", Vec3(0.5, 0, kCubeZ + 0.012));
  PredicateResult r = OnTable(Scene(), state_, Id("red_cube"), 0.01);
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"red cube's bottom is 1.2 cm above the table top, tolerance 1.0 cm", "inside"});
  // The table top spans x in [-0.4, 1.2].
  Put("red_cube", Vec3(1.2 - kEps, 0, kCubeZ));
  EXPECT_TRUE(OnTable(Scene(), state_, Id("red_cube"), 0.01).holds);
  Put("red_cube", Vec3(1.203, 0, kCubeZ));
  r = OnTable(Scene(), state_, Id("red_cube"), 0.01);
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"(120.3, 0.0) cm is outside the table's extent"});
  // Dropped to the floor.
  Put("red_cube", Vec3(1.4, 0, 0.025));
  r = OnTable(Scene(), state_, Id("red_cube"), 0.01);
  EXPECT_FALSE(r.holds);
  ExpectReason(r, {"101.5 cm below the table top"});
  // A tilted box rests on its lower edge: half height grows with the tilt.
  const double tilt = M_PI / 4;
  const double half = 0.025 * std::sqrt(2.0);
  Put("red_cube", Vec3(0.5, 0, 1.015 + half), Quat(Eigen::AngleAxisd(tilt, Vec3::UnitX())));
  EXPECT_TRUE(OnTable(Scene(), state_, Id("red_cube"), 0.001).holds);
}

TEST_F(PredicatesTest, EvaluateGoalOfTheDefaultScenario) {
  const Scenario s = LoadScenario(ScenarioPath("default"), Scene());
  ApplyLayout(SampleLayout(s, Scene(), 0), Scene(), state_);
  GoalResult goal = EvaluateGoal(s.goal, Scene(), state_);
  ASSERT_EQ(goal.results.size(), 1u);
  EXPECT_FALSE(goal.all_hold);
  EXPECT_NE(goal.Summary().find("red cube is"), std::string::npos) << goal.Summary();
  const Vec3 blue = state_.ObjectPose(Id("blue_cube")).position;
  Put("red_cube", blue + Vec3(0.003, -0.002, kEdge));
  goal = EvaluateGoal(s.goal, Scene(), state_);
  EXPECT_TRUE(goal.all_hold) << goal.results[0].reason;
  EXPECT_TRUE(goal.Summary().empty());
}

TEST_F(PredicatesTest, EvaluateGoalOfTheLongHorizonScenarioIsConsistent) {
  // Final state of the long-horizon task: green 8 cm left of purple, on the table, blue untouched.
  const Scenario s = LoadScenario(ScenarioPath("long_horizon"), Scene());
  ApplyLayout(SampleLayout(s, Scene(), 0), Scene(), state_);
  EXPECT_FALSE(EvaluateGoal(s.goal, Scene(), state_).all_hold);
  const Vec3 purple = state_.ObjectPose(Id("purple_cube")).position;
  Put("green_cube", purple + Vec3(0.0, 0.08, 0.0));
  const GoalResult goal = EvaluateGoal(s.goal, Scene(), state_);
  EXPECT_TRUE(goal.all_hold) << goal.Summary();
}

TEST_F(PredicatesTest, SettledPhysicsSatisfiesTheGoalOfTheSlipScenario) {
  // A cube dropped 2 mm above the blue cube settles on it under contact physics; the tolerances of
  // a real scenario file accept the settled state.
  const Scenario s = LoadScenario(ScenarioPath("slip"), Scene());
  ApplyLayout(SampleLayout(s, Scene(), 0), Scene(), state_);
  const Vec3 blue = state_.ObjectPose(Id("blue_cube")).position;
  Put("red_cube", blue + Vec3(0.004, 0.0, kEdge + 0.002));
  state_.StepFor(1.0);
  const GoalResult goal = EvaluateGoal(s.goal, Scene(), state_);
  EXPECT_TRUE(goal.all_hold) << goal.Summary();
  EXPECT_TRUE(OnTable(Scene(), state_, Id("blue_cube"), 0.01).holds);
  EXPECT_FALSE(OnTable(Scene(), state_, Id("red_cube"), 0.01).holds);
}

TEST_F(PredicatesTest, EveryPredicateDescribesItself) {
  Predicate p = Directed(PredicateKind::kLeftOf, Frame::kCamera, 0.04, 0.15, 0.05);
  EXPECT_EQ(p.Describe(), "green cube left of purple cube in the camera frame, 4.0-15.0 cm away (lateral tolerance 5.0 cm)");
  p.kind = PredicateKind::kOnTop;
  p.tolerance = 0.015;
  EXPECT_EQ(p.Describe(), "green cube on top of purple cube (tolerance 1.5 cm)");
}

}  // namespace
}  // namespace kecra::scenario
