// Rigid transforms and orientation conventions shared by all components.
// Frames are right-handed; lengths in metres, angles in radians.
#pragma once

#include <Eigen/Geometry>

namespace kecra {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Transform = Eigen::Isometry3d;  // maps points of a child frame into a parent frame

// Rotation from roll-pitch-yaw (fixed axes x, then y, then z: R = Rz(yaw)·Ry(pitch)·Rx(roll)), rad.
Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw);

// Roll-pitch-yaw (rad) of a rotation, inverse of RotationFromRpy; pitch in [-π/2, π/2].
Vec3 RpyFromRotation(const Eigen::Matrix3d& rotation);

// Transform from a position (m) and a rotation.
Transform MakeTransform(const Vec3& position, const Eigen::Matrix3d& rotation);

// Angle (rad, in [0, π]) of the relative rotation between two orientations.
double RotationDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace kecra
