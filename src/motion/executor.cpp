#include "kecra/motion/executor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/core/units.hpp"
#include "kecra/motion/grasp.hpp"

namespace kecra::motion {
namespace {

using Clock = std::chrono::steady_clock;

// Ticks with fewer than two pads on a held object before it counts as slipped (50 ms at 100 Hz).
constexpr int kSlipTicks = 5;
constexpr double kArrivePosition = 0.002;  // m
constexpr double kArriveAngle = 0.02;      // rad
constexpr double kMinimumBaseDistance = 0.15;  // m from the shoulder: inside the arm itself

double SmoothStep(double s) { return s * s * (3.0 - 2.0 * s); }

}  // namespace

const char* ExecutionStatusName(ExecutionStatus status) { return NameOf(kExecutionStatusNames, status); }

void to_json(nlohmann::json& j, const ExecutionEvent& event) {
  j = {{"t", event.time}, {"pose", event.pose_index}, {"text", event.text}};
}

void from_json(const nlohmann::json& j, ExecutionEvent& event) {
  event.time = j.at("t").get<double>();
  event.pose_index = j.at("pose").get<int>();
  event.text = j.at("text").get<std::string>();
}

void to_json(nlohmann::json& j, const ExecutionReport& report) {
  j = {{"status", ExecutionStatusName(report.status)},
       {"issues", report.issues},
       {"events", report.events},
       {"dropped_objects", report.dropped_objects},
       {"sim_seconds", report.sim_seconds},
       {"wall_seconds", report.wall_seconds},
       {"step_wall_seconds", report.step_wall_seconds},
       {"steps", report.steps}};
}

void from_json(const nlohmann::json& j, ExecutionReport& report) {
  const std::string status = j.at("status").get<std::string>();
  const auto parsed = ValueOf(kExecutionStatusNames, status);
  if (!parsed) throw InputError("unknown execution status '" + status + "'; expected " + NameList(kExecutionStatusNames));
  report.status = *parsed;
  report.issues = j.at("issues").get<std::vector<PoseIssue>>();
  report.events = j.at("events").get<std::vector<ExecutionEvent>>();
  report.dropped_objects = j.at("dropped_objects").get<std::vector<int>>();
  report.sim_seconds = j.at("sim_seconds").get<double>();
  report.wall_seconds = j.at("wall_seconds").get<double>();
  report.step_wall_seconds = j.at("step_wall_seconds").get<double>();
  report.steps = j.at("steps").get<long>();
}

std::string ExecutionReport::Summary() const {
  std::ostringstream out;
  out << "execution " << ExecutionStatusName(status) << " after " << sim_seconds << " s simulated\n";
  for (const PoseIssue& issue : issues) out << "  issue: " << issue.Text() << "\n";
  for (const ExecutionEvent& event : events) {
    out << "  t=" << event.time << " s";
    if (event.pose_index >= 0) out << " pose " << event.pose_index;
    out << ": " << event.text << "\n";
  }
  return out.str();
}

// The mutable state of one Execute call.
struct Executor::Run {
  Executor& executor;
  sim::SceneState& state;
  const std::vector<SlipEvent>& slips;
  ExecutionReport report;
  std::array<JointVector, 2> q_command{};
  std::array<Transform, 2> tcp_command{};
  std::array<bool, 2> gripper_closed{};
  std::array<std::optional<int>, 2> held{};
  std::array<int, 2> slip_ticks{};
  std::vector<bool> slip_applied;
  std::optional<double> loosen_until;
  sim::ArmSide loosen_arm = sim::ArmSide::kRight;
  double next_frame = 0.0;
  int pose_index = -1;

  Run(Executor& e, sim::SceneState& s, const std::vector<SlipEvent>& sl)
      : executor(e), state(s), slips(sl), slip_applied(sl.size(), false) {
    for (sim::ArmSide arm : sim::kArmSides) {
      const int a = static_cast<int>(arm);
      q_command[a] = state.ArmTarget(arm);
      tcp_command[a] = executor.ik_.Forward(arm, q_command[a]);
      const sim::ArmInfo& info = state.model().arm(arm);
      gripper_closed[a] = state.mj()->ctrl[info.finger_actuators[0]] < 0.5 * info.finger_open;
      held[a] = GraspedObject(state, arm);
    }
    next_frame = state.time();
  }

  const sim::SceneModel& scene() const { return state.model(); }
  const ExecutorOptions& options() const { return executor.options_; }

  void Event(std::string text) { report.events.push_back({state.time(), pose_index, std::move(text)}); }

  // Applies a slip: loosen the grip of the arm holding the object, or displace the object.
  void ApplySlip(const SlipEvent& slip) {
    const std::string name = scene().objects().at(slip.object).display_name;
    if (slip.mode == SlipEvent::Mode::kDisplace) {
      const sim::BodyPose pose = state.ObjectPose(slip.object);
      state.SetObjectPose(slip.object, pose.position + slip.offset, pose.orientation);
      Event("perturbation: " + name + " displaced by " + Cm(slip.offset.norm()) + " cm");
      return;
    }
    sim::ArmSide arm = sim::ArmSide::kRight;
    for (sim::ArmSide side : sim::kArmSides) {
      if (held[static_cast<int>(side)] == slip.object) arm = side;
    }
    state.SetGripperOpening(arm, slip.opening);
    loosen_until = state.time() + slip.duration;
    loosen_arm = arm;
    Event(std::string("perturbation: ") + sim::ArmName(arm) + " grip on " + name + " loosened");
  }

  // Slips due now: at a time, or at the midpoint of the current pose's motion.
  void TriggerSlips(bool at_pose_midpoint) {
    for (std::size_t k = 0; k < slips.size(); ++k) {
      if (slip_applied[k]) continue;
      const SlipEvent& slip = slips[k];
      const bool due = (slip.at_time && state.time() >= *slip.at_time) ||
                       (slip.during_pose && at_pose_midpoint && *slip.during_pose == pose_index);
      if (due) {
        slip_applied[k] = true;
        ApplySlip(slip);
      }
    }
  }

  // One control tick: targets are set; step the physics, watch the grips, record frames.
  void Tick() {
    TriggerSlips(false);
    if (loosen_until && state.time() >= *loosen_until) {
      const int a = static_cast<int>(loosen_arm);
      state.SetGripperOpening(loosen_arm, gripper_closed[a] ? 0.0 : 1.0);
      loosen_until.reset();
      Event(std::string(sim::ArmName(loosen_arm)) + " grip restored");
    }
    const auto start = Clock::now();
    state.Step(options().control_decimation);
    report.step_wall_seconds += std::chrono::duration<double>(Clock::now() - start).count();
    report.steps += options().control_decimation;
    for (sim::ArmSide arm : sim::kArmSides) {
      const int a = static_cast<int>(arm);
      if (!held[a]) continue;
      slip_ticks[a] = PadsTouching(state, arm, *held[a]) == 2 ? 0 : slip_ticks[a] + 1;
      if (slip_ticks[a] >= kSlipTicks) {
        Event(scene().objects()[*held[a]].display_name + " slipped from the " + sim::ArmName(arm) + " gripper");
        report.dropped_objects.push_back(*held[a]);
        held[a].reset();
        slip_ticks[a] = 0;
      }
    }
    if (options().on_frame && state.time() >= next_frame) {
      options().on_frame(state);
      next_frame += options().frame_interval;
    }
  }

  double ControlPeriod() const { return options().control_decimation * scene().mj()->opt.timestep; }

  void SetCommand(sim::ArmSide arm, const JointVector& q, const Transform& tcp) {
    const int a = static_cast<int>(arm);
    q_command[a] = q;
    tcp_command[a] = tcp;
    state.SetArmTarget(arm, q);
  }

  // Straight line in Cartesian space from the commanded TCP pose to `goal` (base frame).
  bool MoveCartesian(sim::ArmSide arm, const Transform& goal) {
    const int a = static_cast<int>(arm);
    const Transform start = tcp_command[a];
    const double distance = (goal.translation() - start.translation()).norm();
    const double angle = RotationDistance(start.linear(), goal.linear());
    const double duration = std::max({distance / options().linear_speed, angle / options().angular_speed, 0.1});
    const int ticks = static_cast<int>(std::ceil(duration / ControlPeriod()));
    const Quat q0(start.linear()), q1(goal.linear());
    for (int k = 1; k <= ticks; ++k) {
      const double s = SmoothStep(static_cast<double>(k) / ticks);
      const Transform waypoint = MakeTransform(start.translation() + s * (goal.translation() - start.translation()),
                                               q0.slerp(s, q1).toRotationMatrix());
      IkResult ik = executor.ik_.Track(arm, waypoint, q_command[a], k == ticks ? 50 : 5);
      if (ik.position_error > 0.01 || ik.orientation_error > 0.05) {
        ik = executor.ik_.Solve(arm, waypoint, q_command[a]);
        if (!ik.ok()) {
          report.status = ExecutionStatus::kTrackingFailure;
          report.issues.push_back({PoseIssueKind::kTrackingFailure, pose_index, arm, 0, {s}, ik.Describe()});
          return false;
        }
      }
      SetCommand(arm, ik.q, waypoint);
      if (2 * k >= ticks && 2 * (k - 1) < ticks) TriggerSlips(true);
      Tick();
    }
    return true;
  }

  // Joint-space move to `goal` (used for the ready pose).
  void MoveJoints(sim::ArmSide arm, const JointVector& goal) {
    const int a = static_cast<int>(arm);
    const JointVector start = q_command[a];
    double largest = 0;
    for (int i = 0; i < sim::kArmJoints; ++i) largest = std::max(largest, std::abs(goal[i] - start[i]));
    const int ticks = std::max(1, static_cast<int>(std::ceil(std::max(largest / options().joint_speed, 0.2) / ControlPeriod())));
    for (int k = 1; k <= ticks; ++k) {
      const double s = SmoothStep(static_cast<double>(k) / ticks);
      JointVector q;
      for (int i = 0; i < sim::kArmJoints; ++i) q[i] = start[i] + s * (goal[i] - start[i]);
      SetCommand(arm, q, executor.ik_.Forward(arm, q));
      if (2 * k >= ticks && 2 * (k - 1) < ticks) TriggerSlips(true);
      Tick();
    }
  }

  // Waits until the arm's TCP reaches its commanded pose.
  void Settle(sim::ArmSide arm) {
    const int a = static_cast<int>(arm);
    const double deadline = state.time() + options().settle_timeout;
    double error = 0, angle = 0;
    while (state.time() < deadline) {
      const Transform actual = state.TcpInBase(arm);
      error = (actual.translation() - tcp_command[a].translation()).norm();
      angle = RotationDistance(actual.linear(), tcp_command[a].linear());
      if (error < kArrivePosition && angle < kArriveAngle) return;
      Tick();
    }
    Event(std::string("the ") + sim::ArmName(arm) + " arm did not settle within " +
          std::to_string(options().settle_timeout) + " s (TCP " + Cm(error) + " cm from its target)");
  }

  // Opens or closes the gripper and waits until the fingers stop (or grip).
  void ActuateGripper(sim::ArmSide arm, bool close) {
    const int a = static_cast<int>(arm);
    if (gripper_closed[a] == close) return;
    gripper_closed[a] = close;
    state.SetGripperOpening(arm, close ? 0.0 : 1.0);
    if (!close && held[a]) {  // an intended release, not a slip
      Event(std::string(sim::ArmName(arm)) + " gripper released " + scene().objects()[*held[a]].display_name);
      held[a].reset();
    }
    const sim::ArmInfo& info = scene().arm(arm);
    const int finger_dof = scene().mj()->jnt_dofadr[info.finger_joints[0]];
    const double start = state.time();
    int still = 0;
    while (state.time() - start < options().gripper_timeout) {
      Tick();
      still = std::abs(state.mj()->qvel[finger_dof]) < 2e-3 ? still + 1 : 0;
      if (state.time() - start > 0.15 && still >= 5) break;
    }
    if (close) {
      held[a] = GraspedObject(state, arm);
      slip_ticks[a] = 0;
      Event(std::string(sim::ArmName(arm)) + " gripper closed" +
            (held[a] ? " on " + scene().objects()[*held[a]].display_name : " on nothing"));
    }
  }
};

Executor::Executor(const sim::SceneModel& scene, ExecutorOptions options)
    : scene_(scene), options_(std::move(options)), ik_(scene) {}

std::vector<PoseIssue> Executor::Validate(const sim::SceneState& state, const std::vector<Pose>& poses) const {
  std::vector<PoseIssue> issues;
  std::array<JointVector, 2> q{state.ArmTarget(sim::ArmSide::kRight), state.ArmTarget(sim::ArmSide::kLeft)};
  if (poses.empty()) issues.push_back({PoseIssueKind::kEmptyList, -1, std::nullopt, 0, {}, ""});
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose& pose = poses[i];
    const int index = static_cast<int>(i);
    const int a = static_cast<int>(pose.arm);
    if (!pose.position.allFinite() || !pose.rpy.allFinite()) {
      issues.push_back({PoseIssueKind::kNonFinitePose, index, pose.arm, 0, {}, ""});
      continue;
    }
    if (pose.IsReady()) {
      q[a] = scene_.arm(pose.arm).ready;
      continue;
    }
    const Vec3 world = scene_.arm(pose.arm).world_from_base * pose.position;
    const double lowest = scene_.table_top_z() + options_.table_clearance;
    if (world.z() < lowest) {
      issues.push_back({PoseIssueKind::kBelowTable, index, pose.arm, 0,
                        {pose.position.z(), lowest - world.z(), options_.table_clearance}, ""});
      continue;
    }
    const double reach = ik_.DistanceFromShoulder(pose.arm, pose.position);
    if (reach > ArmIk::kReach || reach < kMinimumBaseDistance) {
      issues.push_back({PoseIssueKind::kOutsideWorkspace, index, pose.arm, 0,
                        {pose.position.x(), pose.position.y(), pose.position.z(), reach, kMinimumBaseDistance, ArmIk::kReach},
                        ""});
      continue;
    }
    IkOptions ik_options;
    ik_options.seed = 1000 + i;
    const IkResult ik = ik_.Solve(pose.arm, pose.TargetInBase(), q[a], ik_options);
    if (!ik.ok()) {
      issues.push_back({PoseIssueKind::kNoIkSolution, index, pose.arm, 0, {}, ik.Describe()});
      continue;
    }
    q[a] = ik.q;
  }
  return issues;
}

ExecutionReport Executor::Execute(sim::SceneState& state, const std::vector<Pose>& poses,
                                  const std::vector<SlipEvent>& slips) {
  const auto wall_start = Clock::now();
  const double sim_start = state.time();
  Run run(*this, state, slips);
  run.report.issues = Validate(state, poses);
  if (!run.report.issues.empty()) {
    run.report.status = ExecutionStatus::kRejected;
    return std::move(run.report);
  }
  try {
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const Pose& pose = poses[i];
      run.pose_index = static_cast<int>(i);
      if (pose.IsReady()) {
        run.MoveJoints(pose.arm, scene_.arm(pose.arm).ready);
      } else if (!run.MoveCartesian(pose.arm, pose.TargetInBase())) {
        break;
      }
      run.Settle(pose.arm);
      run.ActuateGripper(pose.arm, pose.gripper_closed);
    }
  } catch (const SimulationError& e) {
    run.report.status = ExecutionStatus::kSimulationError;
    run.report.issues.push_back({PoseIssueKind::kSimulation, run.pose_index, std::nullopt, 0, {}, e.what()});
  }
  run.report.sim_seconds = state.time() - sim_start;
  run.report.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return std::move(run.report);
}

}  // namespace kecra::motion
