#include "kecra/sim/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "kecra/core/error.hpp"

namespace kecra::sim {
namespace {

const char* kCubes[] = {"red_cube", "blue_cube", "green_cube", "purple_cube"};

TEST(SceneTest, IndexesArmsObjectsAndTable) {
  auto scene = SceneModel::LoadDefault();
  EXPECT_NEAR(scene->table_top_z(), 1.015, 1e-9);
  ASSERT_EQ(scene->objects().size(), 6u);
  for (const char* name : kCubes) {
    const auto index = scene->FindObject(name);
    ASSERT_TRUE(index) << name;
    const ObjectInfo& cube = scene->objects()[*index];
    EXPECT_NEAR(cube.extents.x(), 0.05, 1e-9);
    EXPECT_NEAR(cube.mass, 1.0, 1e-9);
  }
  EXPECT_TRUE(scene->FindObject("beer can"));
  EXPECT_FALSE(scene->FindObject("yellow cube"));
}

TEST(SceneTest, CubesSettleOnTheTableAndStayPut) {
  auto scene = SceneModel::LoadDefault();
  SceneState state(*scene);
  state.StepFor(1.0);
  std::vector<Vec3> settled;
  for (const char* name : kCubes) {
    const Vec3 p = state.ObjectPose(*scene->FindObject(name)).position;
    EXPECT_NEAR(p.z(), 1.04, 0.002) << name;
    settled.push_back(p);
  }
  state.StepFor(2.0);
  for (std::size_t i = 0; i < settled.size(); ++i) {
    const Vec3 p = state.ObjectPose(*scene->FindObject(kCubes[i])).position;
    EXPECT_LT((p - settled[i]).norm(), 1e-3) << kCubes[i];
  }
}

TEST(SceneTest, ArmsHoldTheReadyPoseUnderGravity) {
  auto scene = SceneModel::LoadDefault();
  SceneState state(*scene);
  std::array<Vec3, 2> ready;
  for (ArmSide side : kArmSides) ready[static_cast<int>(side)] = state.TcpInWorld(side).translation();
  for (double t : {1.0, 2.0}) {
    state.StepFor(t);
    for (ArmSide side : kArmSides) {
      const Vec3 now = state.TcpInWorld(side).translation();
      EXPECT_LT((now - ready[static_cast<int>(side)]).norm(), 1e-3) << ArmName(side) << " at " << state.time();
    }
  }
}

TEST(SceneTest, ResetRestoresTheDefaultLayout) {
  auto scene = SceneModel::LoadDefault();
  SceneState state(*scene);
  const int red = *scene->FindObject("red cube");
  const Vec3 start = state.ObjectPose(red).position;
  state.SetObjectPose(red, Vec3(0.6, -0.2, 1.04));
  EXPECT_NEAR(state.ObjectPose(red).position.y(), -0.2, 1e-12);
  state.ResetToReady();
  EXPECT_LT((state.ObjectPose(red).position - start).norm(), 1e-12);
  EXPECT_NEAR(start.x(), 0.50, 1e-9);
  EXPECT_NEAR(start.y(), -0.475, 1e-9);
}

TEST(SceneTest, MissingModelFileIsAnInputErrorNamingThePath) {
  try {
    SceneModel::Load("/nonexistent/scene.xml");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.xml"), std::string::npos);
  }
}

TEST(SceneTest, InvalidModelFileCarriesMujocosMessage) {
  const auto path = std::filesystem::temp_directory_path() / "kecra_invalid_scene.xml";
  std::ofstream(path) << "<mujoco><worldbody><geom type=\"box\" size=\"oops\"/></worldbody></mujoco>";
  try {
    SceneModel::Load(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("size"), std::string::npos) << message;
  }
  std::filesystem::remove(path);
}

TEST(SceneTest, DivergingSimulationThrowsInsteadOfResettingSilently) {
  auto scene = SceneModel::LoadDefault();
  SceneState state(*scene);
  state.mutable_mj()->qvel[scene->objects()[0].dof_adr] = std::nan("");
  EXPECT_THROW(state.Step(5), SimulationError);
}

}  // namespace
}  // namespace kecra::sim

namespace kecra::sim {
namespace {

TEST(SceneSnapshotTest, RestoreGivesTheSameWorldAndTheSameFuture) {
  auto scene = SceneModel::LoadDefault();
  SceneState state(*scene);
  state.StepFor(0.2);
  const std::string snapshot = state.SaveSnapshot();
  state.StepFor(0.5);
  const Vec3 later = state.ObjectPose(0).position;
  state.SetObjectPose(0, Vec3(0.7, -0.2, 1.3));
  state.RestoreSnapshot(snapshot);
  EXPECT_NEAR(state.time(), 0.2, 1e-12);
  state.StepFor(0.5);
  EXPECT_LT((state.ObjectPose(0).position - later).norm(), 1e-12);
  EXPECT_THROW(state.RestoreSnapshot(snapshot.substr(1)), InputError);
}

}  // namespace
}  // namespace kecra::sim
