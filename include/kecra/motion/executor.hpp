// Executes validated pose lists on the arms in physics: straight Cartesian segments at bounded
// speed, IK tracking at the control rate, gripper changes after arrival, grasp and slip detection,
// and scheduled perturbations (slips). Nothing moves unless the whole list validates.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/core/enum_names.hpp"
#include "kecra/motion/ik.hpp"
#include "kecra/motion/pose.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::motion {

// A scheduled slip: the grip loosens (the gripper opens partly for a while) or the object is
// displaced, during the motion of a pose (at its midpoint) or at a simulated time.
struct SlipEvent {
  enum class Mode { kLoosen, kDisplace };
  int object = -1;                 // index into SceneModel::objects()
  Mode mode = Mode::kLoosen;
  std::optional<int> during_pose;  // 0-based pose index
  std::optional<double> at_time;   // s of simulated time
  double opening = 1.0;            // loosen: gripper opening in [0, 1] while loosened
  double duration = 0.3;           // loosen: s
  Vec3 offset = Vec3::Zero();      // displace: world-frame offset, m
};

struct ExecutorOptions {
  double linear_speed = 0.25;   // TCP speed along a segment, m/s
  double angular_speed = 1.5;   // TCP rotation speed, rad/s
  double joint_speed = 1.0;     // joint speed of moves to the ready pose, rad/s
  int control_decimation = 5;   // physics steps per control tick (5 × 2 ms = 100 Hz)
  double settle_timeout = 1.5;  // s to wait for the arm to reach a pose's end
  double gripper_timeout = 1.5; // s to wait for the fingers to settle or grip
  double table_clearance = 0.02;  // lowest TCP height above the table top, m
  double frame_interval = 1.0 / 30.0;  // s between on_frame calls
  std::function<void(const sim::SceneState&)> on_frame;  // e.g. a video recorder
};

enum class ExecutionStatus {
  kCompleted,        // every pose ran (the goal may still be unmet: judge with the predicates)
  kRejected,         // validation failed; nothing moved
  kTrackingFailure,  // a segment could not be followed (IK lost the path)
  kSimulationError,  // the physics went unstable
};

inline constexpr EnumName<ExecutionStatus> kExecutionStatusNames[] = {
    {ExecutionStatus::kCompleted, "completed"},
    {ExecutionStatus::kRejected, "rejected"},
    {ExecutionStatus::kTrackingFailure, "tracking failure"},
    {ExecutionStatus::kSimulationError, "simulation error"}};
static_assert(IsCompleteTable(kExecutionStatusNames));

// "completed", "rejected", "tracking failure" or "simulation error".
const char* ExecutionStatusName(ExecutionStatus status);

// Something that happened during execution, for logs and for the operator.
struct ExecutionEvent {
  double time = 0.0;   // simulated s
  int pose_index = -1;
  std::string text;    // e.g. "right gripper grasped red cube"
};

struct ExecutionReport {
  ExecutionStatus status = ExecutionStatus::kCompleted;
  std::vector<PoseIssue> issues;  // validation problems (kRejected) or the failure
  std::vector<ExecutionEvent> events;
  std::vector<int> dropped_objects;  // objects that slipped from a gripper, in order
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
  double step_wall_seconds = 0.0;  // wall time inside the physics steps
  long steps = 0;
  bool ok() const { return status == ExecutionStatus::kCompleted; }
  // Issues and events as readable lines.
  std::string Summary() const;
};

// JSON codecs (checkpoints keep the last execution's report with the agent's state).
void to_json(nlohmann::json& j, const ExecutionEvent& event);
void from_json(const nlohmann::json& j, ExecutionEvent& event);
void to_json(nlohmann::json& j, const ExecutionReport& report);
// Throws nlohmann::json::exception for missing fields and InputError for an unknown status.
void from_json(const nlohmann::json& j, ExecutionReport& report);

class Executor {
 public:
  explicit Executor(const sim::SceneModel& scene, ExecutorOptions options = {});

  // Checks a pose list against the current state without moving anything: height above the
  // table, the arm's workspace, and an IK solution within joint limits for each pose (chained
  // from the arm's current joints). Returns every problem, each naming the pose's index.
  std::vector<PoseIssue> Validate(const sim::SceneState& state, const std::vector<Pose>& poses) const;
  // Validates, then runs the poses in physics. Throws only on programming errors.
  ExecutionReport Execute(sim::SceneState& state, const std::vector<Pose>& poses,
                          const std::vector<SlipEvent>& slips = {});

  const ExecutorOptions& options() const { return options_; }

 private:
  struct Run;
  const sim::SceneModel& scene_;
  ExecutorOptions options_;
  ArmIk ik_;
};

}  // namespace kecra::motion
