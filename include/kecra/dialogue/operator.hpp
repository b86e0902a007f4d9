// The contract at the two human checkpoints (Confirm Tasks, Confirm Poses): what the operator is
// shown (a review, built by the agent from its checkpointed state alone) and what they answer
// ("approve", a correction in their words, or a rewind). A person at the terminal, the
// benchmark's scripted operator and a scripted answer list all implement Operator
// (src/operators/); the agent depends only on this header.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "kecra/motion/executor.hpp"
#include "kecra/sim/scene.hpp"
#include "kecra/vocab/pose.hpp"
#include "kecra/vocab/task.hpp"

namespace kecra::dialogue {

struct OperatorAnswer {
  bool approved = false;
  std::string correction;                 // what is wrong, in the operator's words (empty when approved)
  std::optional<std::int64_t> rewind_to;  // a person asks to go back to this checkpoint instead

  static OperatorAnswer Approve() { return {true, "", std::nullopt}; }
  static OperatorAnswer Correct(std::string text) { return {false, std::move(text), std::nullopt}; }
  static OperatorAnswer Rewind(std::int64_t checkpoint_id) { return {false, "", checkpoint_id}; }
};

// What a person sees at Confirm Tasks.
struct TaskReview {
  std::string instruction;
  std::string environment;              // the environment description the planner was given
  std::vector<vocab::SubTask> tasks;    // the proposed plan
  const sim::SceneState* world = nullptr;  // the table as it is now (what a person at the cell sees)
  std::filesystem::path image;          // rendered scene at this checkpoint (may be empty)
  int round = 0;                        // 0 for the first plan, +1 per earlier correction
  std::string thread_id;
  std::int64_t checkpoint_id = 0;       // the checkpoint waiting for this answer
};

// What a person sees at Confirm Poses: the executed result in the (simulated) world.
struct PoseReview {
  std::string instruction;
  std::vector<vocab::SubTask> tasks;
  std::vector<vocab::Pose> poses;        // what was executed
  motion::ExecutionReport execution;     // what happened: grasps, slips, drops
  const sim::SceneState* world = nullptr;  // the physical state after execution
  std::filesystem::path image;           // rendered scene after execution (may be empty)
  int round = 0;                         // 0 for the first execution, +1 per earlier correction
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

// The Confirm Tasks review as a person reads it: the environment and the numbered sub-tasks.
std::string FormatTaskReview(const TaskReview& review);
// The Confirm Poses review as a person reads it: the executed poses and what happened, with the
// objects that dropped named.
std::string FormatPoseReview(const PoseReview& review);

}  // namespace kecra::dialogue
