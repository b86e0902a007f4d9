#include "kecra/render/camera.hpp"

#include <gtest/gtest.h>

namespace kecra::render {
namespace {

TEST(CameraModelTest, FocalLengthFollowsVerticalFieldOfView) {
  // The scene camera: fovy 58.7° at 640x360 gives a focal length of about 320 px.
  const CameraModel cam = CameraModel::FromFovy(58.7, 640, 360);
  EXPECT_NEAR(cam.fy, 320.0, 1.0);
  EXPECT_DOUBLE_EQ(cam.fx, cam.fy);
  EXPECT_DOUBLE_EQ(cam.cx, 320.0);
  EXPECT_DOUBLE_EQ(cam.cy, 180.0);
}

TEST(CameraModelTest, ProjectAndUnprojectAreInverse) {
  CameraModel cam = CameraModel::FromFovy(58.7, 1280, 720);
  cam.world_from_camera = MakeTransform(Vec3(1.5, 0, 2.0), RotationFromRpy(-2.3, 0.1, 1.5));
  const Vec3 point = cam.world_from_camera * Vec3(0.1, -0.05, 1.3);
  const auto pixel = cam.Project(point);
  ASSERT_TRUE(pixel);
  EXPECT_LT((cam.Unproject(pixel->x(), pixel->y(), pixel->z()) - point).norm(), 1e-12);
  EXPECT_FALSE(cam.Project(cam.world_from_camera * Vec3(0, 0, -1)));
}

}  // namespace
}  // namespace kecra::render
