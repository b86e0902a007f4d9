#include "kecra/motion/pose.hpp"

namespace kecra::motion {

Pose PoseFromWorld(const sim::SceneModel& scene, sim::ArmSide arm, const Vec3& world_position,
                   const Vec3& rpy, bool gripper_closed) {
  Pose pose;
  pose.position = scene.arm(arm).world_from_base.inverse() * world_position;
  pose.rpy = rpy;
  pose.arm = arm;
  pose.gripper_closed = gripper_closed;
  return pose;
}

}  // namespace kecra::motion
