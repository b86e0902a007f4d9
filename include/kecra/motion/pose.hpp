// The paper's 8-value pose, [x, y, z, roll, pitch, yaw, arm, gripper], and its parsing.
// Position (m) and roll-pitch-yaw (rad, R = Rz(yaw)·Ry(pitch)·Rx(roll)) of the TCP in the chosen
// arm's base frame; arm 1 = left, 0 = right; gripper 1 = closed, 0 = open; x = y = z = 0 means
// "go to the ready pose". Downward grasp orientation is (0, π, 0).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "kecra/core/geometry.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::motion {

struct Pose {
  Vec3 position = Vec3::Zero();  // TCP in the arm's base frame, m
  Vec3 rpy = Vec3::Zero();       // roll, pitch, yaw, rad
  sim::ArmSide arm = sim::ArmSide::kRight;
  bool gripper_closed = false;

  // True when the pose asks for the ready pose (x, y, z all zero).
  bool IsReady() const { return position.isZero(0.0); }
  // TCP target as a transform in the arm's base frame.
  Transform TargetInBase() const;
  // The pose as the 8 values of the paper's format.
  std::vector<double> ToValues() const;
};

// A reason why a pose cannot be executed, with its index in the list (0-based).
struct PoseIssue {
  int index = -1;      // -1: the list as a whole
  std::string reason;  // e.g. "pose 3: z = -0.02 m puts the TCP 3.5 cm below the table clearance"
};

// Result of reading a pose list: the poses that parsed, and every problem found.
struct PoseListParse {
  std::vector<Pose> poses;
  std::vector<PoseIssue> issues;
  bool ok() const { return issues.empty(); }
};

// Parses a JSON pose list: an array of 8-number arrays, or an object {"poses": [...]}.
// Never throws on bad content: malformed JSON, wrong shapes, non-numbers, non-finite values and
// arm/gripper values outside {0, 1} become issues naming the pose's index.
PoseListParse ParsePoseList(std::string_view json_text);

// Pose list as JSON text (an array of 8-number arrays), fixed 4 decimals.
std::string FormatPoseList(const std::vector<Pose>& poses);

// Makes a pose from a world-frame TCP position (m) and a TCP orientation given as roll-pitch-yaw
// in the arm's base frame (the arms' base frames share the world's axes).
Pose PoseFromWorld(const sim::SceneModel& scene, sim::ArmSide arm, const Vec3& world_position,
                   const Vec3& rpy, bool gripper_closed);

}  // namespace kecra::motion
