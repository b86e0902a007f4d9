// Inverse kinematics of a UR5e TCP: damped least squares on the MuJoCo model's site Jacobian,
// with joint limits and seeded random restarts. Uses a private mjData: never touches an episode.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <string>

#include "kecra/sim/scene.hpp"

namespace kecra::motion {

using JointVector = std::array<double, sim::kArmJoints>;

enum class IkStatus {
  kSolved,
  kOutOfReach,     // the target lies beyond what the arm can reach
  kJointLimits,    // reachable in principle, but every solution found violates joint limits
  kNoConvergence,  // iterations ran out from every start
};

// "solved", "out of reach", "joint limits" or "no convergence".
const char* IkStatusName(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::kNoConvergence;
  JointVector q{};               // the solution (or the best attempt), rad
  double position_error = 0.0;     // m
  double orientation_error = 0.0;  // rad
  int iterations = 0;
  bool ok() const { return status == IkStatus::kSolved; }
  // Human-readable outcome with the residual errors, e.g. "out of reach (TCP 0.93 m from shoulder)".
  std::string Describe() const;
};

struct IkOptions {
  double damping = 0.02;             // λ of the damped least squares
  double position_tolerance = 1e-4;  // m
  double orientation_tolerance = 1e-3;  // rad
  int max_iterations = 150;
  int restarts = 8;           // extra random starts after the given seed
  double max_step = 0.3;      // largest joint change per iteration, rad
  std::uint64_t seed = 1;     // seed of the restarts' random generator
};

class ArmIk {
 public:
  explicit ArmIk(const sim::SceneModel& scene);
  ~ArmIk();
  ArmIk(const ArmIk&) = delete;
  ArmIk& operator=(const ArmIk&) = delete;

  // Solves for the TCP pose `target` given in the arm's base frame, starting from `seed_q`
  // (then from seeded random starts). Prefers the solution closest to `seed_q`.
  IkResult Solve(sim::ArmSide arm, const Transform& target, const JointVector& seed_q,
                 const IkOptions& options = {}) const;
  // A few iterations from `seed_q` only (for tracking a moving target each control tick).
  IkResult Track(sim::ArmSide arm, const Transform& target, const JointVector& seed_q,
                 int iterations = 3) const;
  // TCP pose in the arm's base frame for joint positions q (forward kinematics of the model).
  Transform Forward(sim::ArmSide arm, const JointVector& q) const;
  // Distance (m) from the arm's shoulder (the second joint's axis origin) to a base-frame point.
  double DistanceFromShoulder(sim::ArmSide arm, const Vec3& point_in_base) const;

  // Radius (m) within which TCP targets can be reached: the arm's links plus the tool.
  static constexpr double kReach = 0.85 + 0.095;

 private:
  IkResult Iterate(sim::ArmSide arm, const Transform& target, JointVector q, int iterations,
                   const IkOptions& options) const;
  bool WithinLimits(sim::ArmSide arm, const JointVector& q) const;

  const sim::SceneModel& scene_;
  mjData* scratch_ = nullptr;  // private kinematics workspace
};

}  // namespace kecra::motion
