// Test helper: pose lists for pick, place and handover written from a layout, as the agent's
// Generate Poses node would write them (world positions turned into each arm's base frame).
#pragma once

#include <cmath>
#include <vector>

#include "kecra/motion/pose.hpp"

namespace kecra::testing {

using motion::Pose;
using sim::ArmSide;

constexpr double kCube = 0.05;
constexpr double kApproach = 0.10;  // m above a grasp or place point

// Tool pointing down; yaw 0 squeezes the world's ±y faces, π/2 the ±x faces.
inline Vec3 Down(double yaw = 0.0) { return Vec3(0, M_PI, yaw); }

// Tool horizontal, pointing back toward the arms (-x), fingers vertical: a cube picked with yaw π/2
// turns with the tool, and its world ±y faces and top stay free for the other gripper.
inline Vec3 Sideways() { return Vec3(-M_PI / 2, 0, M_PI / 2); }

inline Pose At(const sim::SceneModel& scene, ArmSide arm, const Vec3& world, const Vec3& rpy, bool closed) {
  return motion::PoseFromWorld(scene, arm, world, rpy, closed);
}

inline Pose Ready(ArmSide arm) {
  Pose pose;
  pose.arm = arm;
  return pose;
}

inline ArmSide Other(ArmSide arm) { return arm == ArmSide::kRight ? ArmSide::kLeft : ArmSide::kRight; }

// Approach from above, descend, close, lift: the cube's centre at `object` (world, m).
inline void AppendPick(std::vector<Pose>& poses, const sim::SceneModel& scene, ArmSide arm, const Vec3& object,
                       double yaw = 0.0) {
  poses.push_back(At(scene, arm, object + Vec3(0, 0, kApproach), Down(yaw), false));
  poses.push_back(At(scene, arm, object, Down(yaw), true));
  poses.push_back(At(scene, arm, object + Vec3(0, 0, kApproach + 0.02), Down(yaw), true));
}

// Carry above, descend so the held cube's centre is at `centre` (world), open, retreat, ready.
inline void AppendPlace(std::vector<Pose>& poses, const sim::SceneModel& scene, ArmSide arm, const Vec3& centre,
                        double yaw = 0.0) {
  poses.push_back(At(scene, arm, centre + Vec3(0, 0, kApproach), Down(yaw), true));
  poses.push_back(At(scene, arm, centre, Down(yaw), true));
  poses.push_back(At(scene, arm, centre, Down(yaw), false));
  poses.push_back(At(scene, arm, centre + Vec3(0, 0, kApproach), Down(yaw), false));
  poses.push_back(Ready(arm));
}

// Centre (world) of a cube resting on top of the cube whose centre is `below`.
inline Vec3 OnTop(const Vec3& below) { return below + Vec3(0, 0, kCube + 0.002); }

// `from` picks the cube at `object` (world, m) and hands it over at `handover` to the other arm,
// which holds it from above, closed, above the handover point; `from` goes back to ready.
inline void AppendHandover(std::vector<Pose>& poses, const sim::SceneModel& scene, ArmSide from, const Vec3& object,
                           const Vec3& handover) {
  const ArmSide to = Other(from);
  const Vec3 back(1, 0, 0);  // along the tool's back
  AppendPick(poses, scene, from, object, M_PI / 2);
  poses.push_back(At(scene, from, handover, Sideways(), true));
  poses.push_back(At(scene, to, handover + Vec3(0, 0, kApproach), Down(), false));
  poses.push_back(At(scene, to, handover, Down(), true));
  poses.push_back(At(scene, from, handover, Sideways(), false));
  poses.push_back(At(scene, from, handover + kApproach * back, Sideways(), false));
  poses.push_back(Ready(from));
  poses.push_back(At(scene, to, handover + Vec3(0, 0, kApproach), Down(), true));
}

}  // namespace kecra::testing
