// Grasp detection from contacts: an object is grasped when both finger pads of a gripper touch it.
#pragma once

#include <optional>

#include "kecra/sim/scene.hpp"

namespace kecra::motion {

// Index (into SceneModel::objects()) of the object both pads of the arm's gripper touch, if any.
std::optional<int> GraspedObject(const sim::SceneState& state, sim::ArmSide arm);

// Number of the arm's pads (0, 1 or 2) touching the object.
int PadsTouching(const sim::SceneState& state, sim::ArmSide arm, int object);

}  // namespace kecra::motion
