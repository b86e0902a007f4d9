#include "kecra/motion/ik.hpp"

#include <gtest/gtest.h>

#include <random>

namespace kecra::motion {
namespace {

TEST(IkTest, RecoversReachablePosesFromTheReadySeed) {
  auto scene = sim::SceneModel::LoadDefault();
  ArmIk ik(*scene);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(0.3, 0.7), y(-0.25, 0.25), z(0.02, 0.35), yaw(-1.5, 1.5);
  for (sim::ArmSide arm : sim::kArmSides) {
    const double y_offset = arm == sim::ArmSide::kRight ? 0.1 : -0.1;
    int solved = 0;
    for (int i = 0; i < 30; ++i) {
      const Transform target = MakeTransform(Vec3(x(rng), y(rng) + y_offset, z(rng)), RotationFromRpy(0, M_PI, yaw(rng)));
      const IkResult result = ik.Solve(arm, target, scene->arm(arm).ready);
      if (!result.ok()) continue;
      ++solved;
      const Transform reached = ik.Forward(arm, result.q);
      EXPECT_LT((reached.translation() - target.translation()).norm(), 2e-4);
      EXPECT_LT(RotationDistance(reached.linear(), target.linear()), 2e-3);
    }
    EXPECT_EQ(solved, 30) << sim::ArmName(arm);
  }
}

TEST(IkTest, SaysWhyWhenThereIsNoSolution) {
  auto scene = sim::SceneModel::LoadDefault();
  ArmIk ik(*scene);
  const auto arm = sim::ArmSide::kRight;
  const IkResult far = ik.Solve(arm, MakeTransform(Vec3(1.5, 0, 0.2), RotationFromRpy(0, M_PI, 0)), scene->arm(arm).ready);
  EXPECT_EQ(far.status, IkStatus::kOutOfReach);
  EXPECT_NE(far.Describe().find("out of reach"), std::string::npos);
}

TEST(IkTest, SameSeedSameSolution) {
  auto scene = sim::SceneModel::LoadDefault();
  ArmIk a(*scene), b(*scene);
  const Transform target = MakeTransform(Vec3(0.5, 0.1, 0.1), RotationFromRpy(0, M_PI, 0.3));
  const auto ra = a.Solve(sim::ArmSide::kLeft, target, scene->arm(sim::ArmSide::kLeft).ready);
  const auto rb = b.Solve(sim::ArmSide::kLeft, target, scene->arm(sim::ArmSide::kLeft).ready);
  EXPECT_EQ(ra.q, rb.q);
}

}  // namespace
}  // namespace kecra::motion
