#include "kecra/motion/ik.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "kecra/core/units.hpp"

namespace kecra::motion {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// The shoulder offset along the base's z axis (the DH d1 of the UR5e), m.
constexpr double kShoulderHeight = 0.1625;

// World pose of a site from MuJoCo's kinematics (site_xpos, row-major site_xmat).
Transform SiteInWorld(const mjData* d, int site) {
  const mjtNum* p = d->site_xpos + 3 * site;
  const mjtNum* r = d->site_xmat + 9 * site;
  Eigen::Matrix3d rotation;
  rotation << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  return MakeTransform(Vec3(p[0], p[1], p[2]), rotation);
}

}  // namespace

const char* IkStatusName(IkStatus status) {
  switch (status) {
    case IkStatus::kSolved: return "solved";
    case IkStatus::kOutOfReach: return "out of reach";
    case IkStatus::kJointLimits: return "joint limits";
    case IkStatus::kNoConvergence: return "no convergence";
  }
  return "unknown";
}

std::string IkResult::Describe() const {
  std::ostringstream out;
  out.precision(3);
  out << IkStatusName(status) << " (residual " << position_error * 100 << " cm, "
      << Degrees(orientation_error) << " deg after " << iterations << " iterations)";
  return out.str();
}

ArmIk::ArmIk(const sim::SceneModel& scene) : scene_(scene), scratch_(mj_makeData(scene.mj())) {
  mj_resetDataKeyframe(scene.mj(), scratch_, scene.ready_key());
}

ArmIk::~ArmIk() { mj_deleteData(scratch_); }

Transform ArmIk::Forward(sim::ArmSide arm, const JointVector& q) const {
  const mjModel* m = scene_.mj();
  const sim::ArmInfo& info = scene_.arm(arm);
  for (int i = 0; i < sim::kArmJoints; ++i) scratch_->qpos[info.qpos_adr[i]] = q[i];
  mj_kinematics(m, scratch_);
  return info.world_from_base.inverse() * SiteInWorld(scratch_, info.tcp_site);
}

double ArmIk::DistanceFromShoulder(sim::ArmSide, const Vec3& point_in_base) const {
  return (point_in_base - Vec3(0, 0, kShoulderHeight)).norm();
}

bool ArmIk::WithinLimits(sim::ArmSide arm, const JointVector& q) const {
  const mjModel* m = scene_.mj();
  const sim::ArmInfo& info = scene_.arm(arm);
  for (int i = 0; i < sim::kArmJoints; ++i) {
    const int j = info.joints[i];
    if (q[i] < m->jnt_range[2 * j] - 1e-9 || q[i] > m->jnt_range[2 * j + 1] + 1e-9) return false;
  }
  return true;
}

IkResult ArmIk::Iterate(sim::ArmSide arm, const Transform& target, JointVector q, int iterations,
                        const IkOptions& options) const {
  const mjModel* m = scene_.mj();
  const sim::ArmInfo& info = scene_.arm(arm);
  const Transform world_target = info.world_from_base * target;
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  IkResult result;
  for (int it = 0; it <= iterations; ++it) {
    for (int i = 0; i < sim::kArmJoints; ++i) scratch_->qpos[info.qpos_adr[i]] = q[i];
    mj_kinematics(m, scratch_);
    const Transform tcp = SiteInWorld(scratch_, info.tcp_site);
    Vector6 error;
    error.head<3>() = world_target.translation() - tcp.translation();
    const Eigen::AngleAxisd rotation_error(world_target.linear() * tcp.linear().transpose());
    error.tail<3>() = rotation_error.angle() * rotation_error.axis();
    result.q = q;
    result.iterations = it;
    result.position_error = error.head<3>().norm();
    result.orientation_error = std::abs(rotation_error.angle());
    if (result.position_error < options.position_tolerance &&
        result.orientation_error < options.orientation_tolerance) {
      result.status = IkStatus::kSolved;
      return result;
    }
    if (it == iterations) break;
    mj_comPos(m, scratch_);
    mj_jacSite(m, scratch_, jacp.data(), jacr.data(), info.tcp_site);
    Matrix6 jacobian;
    for (int i = 0; i < sim::kArmJoints; ++i) {
      const int dof = info.dof_adr[i];
      for (int row = 0; row < 3; ++row) {
        jacobian(row, i) = jacp[row * m->nv + dof];
        jacobian(row + 3, i) = jacr[row * m->nv + dof];
      }
    }
    const Matrix6 damped = jacobian * jacobian.transpose() +
                           options.damping * options.damping * Matrix6::Identity();
    Vector6 step = jacobian.transpose() * damped.ldlt().solve(error);
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > options.max_step) step *= options.max_step / largest;
    for (int i = 0; i < sim::kArmJoints; ++i) {
      const int j = info.joints[i];
      q[i] = std::clamp(q[i] + step[i], m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
    }
  }
  result.status = IkStatus::kNoConvergence;
  return result;
}

IkResult ArmIk::Track(sim::ArmSide arm, const Transform& target, const JointVector& seed_q,
                      int iterations) const {
  IkOptions options;
  return Iterate(arm, target, seed_q, iterations, options);
}

IkResult ArmIk::Solve(sim::ArmSide arm, const Transform& target, const JointVector& seed_q,
                      const IkOptions& options) const {
  const double distance = DistanceFromShoulder(arm, target.translation());
  if (distance > kReach) {
    IkResult result;
    result.status = IkStatus::kOutOfReach;
    result.q = seed_q;
    result.position_error = distance - kReach;
    return result;
  }
  const mjModel* m = scene_.mj();
  const sim::ArmInfo& info = scene_.arm(arm);
  std::mt19937_64 rng(options.seed);
  IkResult best;
  double best_distance = 1e18;
  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    JointVector start = seed_q;
    if (attempt > 0) {
      for (int i = 0; i < sim::kArmJoints; ++i) {
        const int j = info.joints[i];
        // Restarts stay within ±π of the seed (most of the ±2π range repeats itself).
        std::uniform_real_distribution<double> around(std::max(m->jnt_range[2 * j], seed_q[i] - kPi),
                                                      std::min(m->jnt_range[2 * j + 1], seed_q[i] + kPi));
        start[i] = around(rng);
      }
    }
    IkResult result = Iterate(arm, target, start, options.max_iterations, options);
    if (result.ok() && !WithinLimits(arm, result.q)) result.status = IkStatus::kJointLimits;
    if (result.ok()) {
      double joint_distance = 0;
      for (int i = 0; i < sim::kArmJoints; ++i) joint_distance += std::abs(result.q[i] - seed_q[i]);
      if (joint_distance < best_distance) best_distance = joint_distance, best = result;
      if (attempt == 0) return best;  // converged from the seed: the nearest branch
    } else if (!best.ok() && (attempt == 0 || result.position_error < best.position_error)) {
      best = result;
    }
  }
  if (!best.ok()) {
    bool at_limit = false;
    for (int i = 0; i < sim::kArmJoints; ++i) {
      const int j = info.joints[i];
      at_limit = at_limit || best.q[i] <= m->jnt_range[2 * j] + 1e-6 || best.q[i] >= m->jnt_range[2 * j + 1] - 1e-6;
    }
    if (at_limit) best.status = IkStatus::kJointLimits;
    else if (best.position_error > 0.02 && distance > kReach - 0.1) best.status = IkStatus::kOutOfReach;
  }
  return best;
}

}  // namespace kecra::motion
