// The paper's 8-value pose as the motion layer uses it: the vocabulary's Pose (vocab/pose.hpp,
// TCP in the arm's base frame) and its parsing, plus the conversion from a world-frame target.
#pragma once

#include "kecra/sim/scene.hpp"
#include "kecra/vocab/pose.hpp"

namespace kecra::motion {

using vocab::FormatPoseList;
using vocab::ParsePoseList;
using vocab::Pose;
using vocab::PoseIssue;
using vocab::PoseIssueKind;
using vocab::PoseListParse;

// Makes a pose from a world-frame TCP position (m) and a TCP orientation given as roll-pitch-yaw
// in the arm's base frame (the arms' base frames share the world's axes).
Pose PoseFromWorld(const sim::SceneModel& scene, sim::ArmSide arm, const Vec3& world_position,
                   const Vec3& rpy, bool gripper_closed);

}  // namespace kecra::motion
