// The MJCF arm agrees with an independent standard-DH computation of the UR5e.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kecra/sim/scene.hpp"

namespace kecra::sim {
namespace {

// UR5e standard DH (public figures): d, a, alpha per joint.
constexpr double kD[6] = {0.1625, 0, 0, 0.1333, 0.0997, 0.0996};
constexpr double kA[6] = {0, -0.425, -0.3922, 0, 0, 0};
constexpr double kAlpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
constexpr double kTcpOffset = 0.095;  // gripper TCP along the flange z axis, m

// World pose of the TCP from DH alone: base at (0, y, 1.03) rotated π about z, then the chain.
Transform DhTcp(double base_y, const std::array<double, 6>& q) {
  Transform t = Transform::Identity();
  t.translate(Vec3(0, base_y, 1.03));
  t.rotate(Eigen::AngleAxisd(M_PI, Vec3::UnitZ()));
  for (int i = 0; i < 6; ++i) {
    t.rotate(Eigen::AngleAxisd(q[i], Vec3::UnitZ()));
    t.translate(Vec3(kA[i], 0, kD[i]));
    t.rotate(Eigen::AngleAxisd(kAlpha[i], Vec3::UnitX()));
  }
  t.translate(Vec3(0, 0, kTcpOffset));
  return t;
}

TEST(KinematicsTest, TcpMatchesDhAtRandomConfigurations) {
  auto scene = SceneModel::LoadDefault();
  SceneState state(*scene);
  std::mt19937_64 rng(20261213);
  for (ArmSide side : kArmSides) {
    const double base_y = side == ArmSide::kLeft ? 0.5 : -0.5;
    const mjModel* m = scene->mj();
    for (int trial = 0; trial < 60; ++trial) {
      std::array<double, 6> q{};
      for (int i = 0; i < 6; ++i) {
        const int j = scene->arm(side).joints[i];
        std::uniform_real_distribution<double> range(m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
        q[i] = range(rng);
      }
      state.SetArmJoints(side, q);
      const Transform model_tcp = state.TcpInWorld(side);
      const Transform dh_tcp = DhTcp(base_y, q);
      EXPECT_LT((model_tcp.translation() - dh_tcp.translation()).norm(), 1e-3) << "trial " << trial;
      EXPECT_LT(RotationDistance(model_tcp.linear(), dh_tcp.linear()) * 180 / M_PI, 0.1) << "trial " << trial;
    }
  }
}

TEST(KinematicsTest, JointLimitsAreThoseOfTheUr5e) {
  auto scene = SceneModel::LoadDefault();
  const mjModel* m = scene->mj();
  for (ArmSide side : kArmSides) {
    for (int i = 0; i < 6; ++i) {
      const int j = scene->arm(side).joints[i];
      const double limit = i == 2 ? M_PI : 2 * M_PI;
      EXPECT_NEAR(m->jnt_range[2 * j], -limit, 1e-5);
      EXPECT_NEAR(m->jnt_range[2 * j + 1], limit, 1e-5);
    }
  }
}

TEST(KinematicsTest, BaseFramesFaceForward) {
  auto scene = SceneModel::LoadDefault();
  for (ArmSide side : kArmSides) {
    const Transform& base = scene->arm(side).world_from_base;
    EXPECT_NEAR(base.translation().y(), side == ArmSide::kLeft ? 0.5 : -0.5, 1e-9);
    EXPECT_NEAR(base.translation().z(), 1.03, 1e-9);
    EXPECT_LT(RotationDistance(base.linear(), Eigen::Matrix3d::Identity()), 1e-9);
  }
  SceneState state(*scene);
  const Transform world = MakeTransform(Vec3(0.5, 0.1, 1.2), RotationFromRpy(0.1, 0.2, 0.3));
  const Transform back = state.BaseToWorld(ArmSide::kLeft, state.WorldToBase(ArmSide::kLeft, world));
  EXPECT_LT((back.translation() - world.translation()).norm(), 1e-12);
  EXPECT_NEAR(state.WorldToBase(ArmSide::kLeft, world).translation().y(), 0.1 - 0.5, 1e-12);
}

}  // namespace
}  // namespace kecra::sim
