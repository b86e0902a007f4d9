// The operator at the two human checkpoints (Confirm Tasks, Confirm Poses): a person at the
// terminal, a scripted operator with preferences (the benchmark's), or a scripted answer list
// (tests). An answer is "approve" or a correction in natural language.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "kecra/agent/tasks.hpp"
#include "kecra/motion/executor.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::agent {

struct OperatorAnswer {
  bool approved = false;
  std::string correction;  // what is wrong, in the operator's words (empty when approved)
  std::optional<std::int64_t> rewind_to;  // a person asks to go back to this checkpoint instead

  static OperatorAnswer Approve() { return {true, "", std::nullopt}; }
  static OperatorAnswer Correct(std::string text) { return {false, std::move(text), std::nullopt}; }
  static OperatorAnswer Rewind(std::int64_t checkpoint_id) { return {false, "", checkpoint_id}; }
};

// What a person sees at Confirm Tasks.
struct TaskReview {
  std::string instruction;
  std::string environment;         // the environment description the planner was given
  std::vector<SubTask> tasks;      // the proposed plan
  std::filesystem::path image;     // rendered scene at this checkpoint (may be empty)
  int round = 0;                   // 0 for the first plan, +1 per earlier correction
  std::string thread_id;
  std::int64_t checkpoint_id = 0;  // the checkpoint waiting for this answer
};

// What a person sees at Confirm Poses: the executed result in the (simulated) world.
struct PoseReview {
  std::string instruction;
  std::vector<SubTask> tasks;
  std::vector<motion::Pose> poses;          // what was executed
  const motion::ExecutionReport* execution = nullptr;  // events: grasps, slips, drops
  const sim::SceneState* world = nullptr;   // the physical state after execution
  std::filesystem::path image;              // rendered scene after execution (may be empty)
  int round = 0;
  std::string thread_id;
  std::int64_t checkpoint_id = 0;
};

class Operator {
 public:
  virtual ~Operator() = default;
  // Approves the proposed sub-tasks or says what is wrong with them.
  virtual OperatorAnswer ReviewTasks(const TaskReview& review) = 0;
  // Approves the executed result or says what is wrong (missed target, dropped cube, ...).
  virtual OperatorAnswer ReviewPoses(const PoseReview& review) = 0;
  // Short description for records, e.g. "scripted(seed 7, beside=left_of)".
  virtual std::string Describe() const = 0;
  // A message for the operator (e.g. why an answer could not be used); ignored by default.
  virtual void Notify(const std::string& message) { (void)message; }
};

}  // namespace kecra::agent
