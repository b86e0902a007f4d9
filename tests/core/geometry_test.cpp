#include "kecra/core/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace kecra {
namespace {

TEST(GeometryTest, RpyRoundTripsAwayFromGimbalLock) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), pitch(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Vec3 rpy(angle(rng), pitch(rng), angle(rng));
    const Eigen::Matrix3d r = RotationFromRpy(rpy.x(), rpy.y(), rpy.z());
    const Vec3 back = RpyFromRotation(r);
    EXPECT_LT(RotationDistance(r, RotationFromRpy(back.x(), back.y(), back.z())), 1e-9);
    EXPECT_NEAR(back.y(), rpy.y(), 1e-9);
  }
}

TEST(GeometryTest, DownwardGraspPointsToolZDown) {
  const Eigen::Matrix3d r = RotationFromRpy(0, M_PI, 0);
  EXPECT_NEAR((r * Vec3::UnitZ() - Vec3(0, 0, -1)).norm(), 0.0, 1e-12);
  const Vec3 rpy = RpyFromRotation(r);  // gimbal-free case, but pitch π is represented differently
  EXPECT_LT(RotationDistance(r, RotationFromRpy(rpy.x(), rpy.y(), rpy.z())), 1e-9);
}

TEST(GeometryTest, RotationDistanceIsTheRelativeAngle) {
  const Eigen::Matrix3d a = RotationFromRpy(0.1, 0.2, 0.3);
  const Eigen::Matrix3d b = a * Eigen::AngleAxisd(0.25, Vec3(1, 1, 0).normalized()).toRotationMatrix();
  EXPECT_NEAR(RotationDistance(a, b), 0.25, 1e-12);
}

}  // namespace
}  // namespace kecra
