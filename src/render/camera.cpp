#include "kecra/render/camera.hpp"

#include <cmath>

#include "kecra/core/units.hpp"

namespace kecra::render {

CameraModel CameraModel::FromFovy(double fovy_deg, int width, int height) {
  CameraModel cam;
  cam.width = width;
  cam.height = height;
  cam.fy = 0.5 * height / std::tan(0.5 * Radians(fovy_deg));
  cam.fx = cam.fy;
  cam.cx = 0.5 * width;
  cam.cy = 0.5 * height;
  return cam;
}

std::optional<Eigen::Vector3d> CameraModel::Project(const Vec3& world_point) const {
  const Vec3 p = world_from_camera.inverse() * world_point;
  if (p.z() <= 0.0) return std::nullopt;
  return Eigen::Vector3d(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy, p.z());
}

Vec3 CameraModel::Unproject(double u, double v, double depth) const {
  const Vec3 p((u - cx) / fx * depth, (v - cy) / fy * depth, depth);
  return world_from_camera * p;
}

Vec3 CameraModel::RayDirection(double u, double v) const {
  return (world_from_camera.linear() * Vec3((u - cx) / fx, (v - cy) / fy, 1.0)).normalized();
}

}  // namespace kecra::render
