// Runs a StateGraph on a thread, one node per step, checkpointing after every step (and once
// before the first) so that a run can be interrupted, resumed, rewound and recovered after a crash.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "kecra/graph/checkpointer.hpp"
#include "kecra/graph/state_graph.hpp"

namespace kecra::graph {

// Saves and restores the world (the MuJoCo state) with each checkpoint, so that a rewind restores
// the world as well as the conversation.
class WorldSnapshotter {
 public:
  virtual ~WorldSnapshotter() = default;
  // The current world state as bytes.
  virtual std::string Save() = 0;
  // Puts the world back into the state `bytes` (from Save) describes.
  virtual void Restore(const std::string& bytes) = 0;
};

// How a call to the runner stopped.
enum class RunStatus {
  kInterrupted,  // a node paused at a human checkpoint; answer with Resume
  kEnded,        // a node routed to kEnd
  kStepCap,      // the branch reached the step cap
};

// "interrupted", "ended" or "step_cap".
const char* RunStatusName(RunStatus status);

// Where the run stands after a call.
struct RunOutcome {
  RunStatus status = RunStatus::kEnded;
  std::string thread_id;
  std::int64_t checkpoint_id = 0;  // the last checkpoint written (or the one returned as is)
  std::string node;                // the interrupted node; kEnd; or the node the cap stopped
  nlohmann::json state;            // the state at that checkpoint
  nlohmann::json interrupt;        // the payload when interrupted, otherwise null
  int steps_taken = 0;             // node executions in this call
  int step_count = 0;              // node executions on this branch since Start
};

// Executes a graph over a checkpoint store. The graph, store and snapshotter must outlive it.
// A node that throws: the exception reaches the caller, and the last checkpoint (written before
// the node ran) holds everything up to it. Every node execution, including re-running an
// interrupted node with its answer, counts one step toward the cap.
class Runner {
 public:
  // Validates the graph; `snapshotter` may be null (no world snapshots); `step_cap` > 0 is the
  // most node executions a branch may take. Throws GraphError / kecra::InputError otherwise.
  Runner(const StateGraph& graph, Checkpointer& checkpointer, WorldSnapshotter* snapshotter,
         int step_cap);

  // Starts a new thread at the entry node with `initial_state` (a JSON object). Throws
  // kecra::InputError when the thread id is empty or already has checkpoints.
  RunOutcome Start(const std::string& thread_id, nlohmann::json initial_state);
  // Answers the thread's latest checkpoint, which must be interrupted; its node re-runs with
  // `answer` as the resume value. Throws kecra::InputError for an unknown thread or when the
  // latest checkpoint is not interrupted.
  RunOutcome Resume(const std::string& thread_id, const nlohmann::json& answer);
  // Rewind: continues from checkpoint `checkpoint_id`, restoring the world snapshot saved with
  // it; new checkpoints descend from it (a new branch; nothing is deleted). `answer` is required
  // when that checkpoint is interrupted and must be null otherwise. An ended or capped checkpoint
  // is returned as is. Throws kecra::InputError for an unknown id or a wrong answer.
  RunOutcome ResumeFrom(std::int64_t checkpoint_id, const nlohmann::json* answer);
  // Recovery after a crash: restores the thread's latest checkpoint and runs on if it is pending;
  // an interrupted, ended or capped checkpoint is returned as is (nothing runs).
  RunOutcome Continue(const std::string& thread_id);

 private:
  RunOutcome RunFrom(const Checkpoint& from, const nlohmann::json* answer);
  RunOutcome OutcomeOf(const Checkpoint& checkpoint, int steps_taken) const;
  void RestoreWorld(const Checkpoint& checkpoint);
  std::optional<std::string> SaveWorld();

  const StateGraph& graph_;
  Checkpointer& checkpointer_;
  WorldSnapshotter* snapshotter_;
  int step_cap_;
};

}  // namespace kecra::graph
