// Pinhole model of the scene camera: intrinsics from MuJoCo's vertical field of view and the image
// size, extrinsics from the camera's pose. Optical frame: x right, y down, z forward (OpenCV's).
// Pixel (u, v) covers [u, u+1) × [v, v+1); its centre is (u + 0.5, v + 0.5); v grows downward.
#pragma once

#include <optional>

#include "kecra/core/geometry.hpp"

namespace kecra::render {

struct CameraModel {
  int width = 0;   // px
  int height = 0;  // px
  double fx = 0, fy = 0;  // focal lengths, px
  double cx = 0, cy = 0;  // principal point, px
  double znear = 0, zfar = 0;  // clipping distances, m
  Transform world_from_camera = Transform::Identity();  // optical frame -> world

  // Intrinsics for a vertical field of view (degrees) and an image size (px); square pixels.
  static CameraModel FromFovy(double fovy_deg, int width, int height);

  // Pixel coordinates (u, v) and depth (m, along the optical axis) of a world point (m);
  // nullopt behind the camera.
  std::optional<Eigen::Vector3d> Project(const Vec3& world_point) const;
  // World point (m) seen at pixel coordinates (u, v) with depth `depth` (m, along the axis).
  Vec3 Unproject(double u, double v, double depth) const;
  // Unit direction, in the world frame, of the ray through pixel coordinates (u, v).
  Vec3 RayDirection(double u, double v) const;
};

}  // namespace kecra::render
