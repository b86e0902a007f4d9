#include "kecra/graph/runner.hpp"

#include "kecra/core/enum_names.hpp"

#include "kecra/core/error.hpp"

namespace kecra::graph {
namespace {

std::string Describe(const CheckpointInfo& info) {
  return "checkpoint " + std::to_string(info.checkpoint_id) + " of thread '" + info.thread_id + "' (" +
         CheckpointStatusName(info.status) + " at '" + info.node + "')";
}

RunStatus RunStatusOf(CheckpointStatus status) {
  switch (status) {
    case CheckpointStatus::kInterrupted: return RunStatus::kInterrupted;
    case CheckpointStatus::kEnded: return RunStatus::kEnded;
    case CheckpointStatus::kStepCap: return RunStatus::kStepCap;
    case CheckpointStatus::kPending: break;
  }
  throw Error("a pending checkpoint is not the outcome of a run");
}

}  // namespace

const char* RunStatusName(RunStatus status) {
  static constexpr EnumName<RunStatus> kNames[] = {
      {RunStatus::kInterrupted, "interrupted"}, {RunStatus::kEnded, "ended"}, {RunStatus::kStepCap, "step_cap"}};
  static_assert(IsCompleteTable(kNames));
  return NameOf(kNames, status);
}

Runner::Runner(const StateGraph& graph, Checkpointer& checkpointer, WorldSnapshotter* snapshotter,
               int step_cap)
    : graph_(graph), checkpointer_(checkpointer), snapshotter_(snapshotter), step_cap_(step_cap) {
  graph_.Validate();
  if (step_cap_ <= 0) throw InputError("the step cap must be positive, got " + std::to_string(step_cap_));
}

RunOutcome Runner::Start(const std::string& thread_id, nlohmann::json initial_state) {
  if (thread_id.empty()) throw InputError("a run needs a thread id");
  if (!initial_state.is_object()) {
    throw InputError("the initial state of thread '" + thread_id + "' must be a JSON object, got " +
                     std::string(initial_state.type_name()));
  }
  if (checkpointer_.HasThread(thread_id)) {
    throw InputError("thread '" + thread_id + "' already has checkpoints in " + checkpointer_.path().string() +
                     "; continue, rewind or recover that thread, or start another thread id");
  }
  NewCheckpoint root;
  root.thread_id = thread_id;
  root.node = graph_.entry();
  root.status = CheckpointStatus::kPending;
  root.state = std::move(initial_state);
  root.world_snapshot = SaveWorld();
  root.step_count = 0;
  const std::int64_t id = checkpointer_.Append(root);
  return RunFrom(checkpointer_.Get(id), nullptr);
}

RunOutcome Runner::Resume(const std::string& thread_id, const nlohmann::json& answer) {
  const Checkpoint latest = checkpointer_.Latest(thread_id);
  if (latest.info.status != CheckpointStatus::kInterrupted) {
    throw InputError("thread '" + thread_id + "' is not waiting for an answer: its latest " +
                     Describe(latest.info) + " is not interrupted");
  }
  RestoreWorld(latest);
  return RunFrom(latest, &answer);
}

RunOutcome Runner::ResumeFrom(std::int64_t checkpoint_id, const nlohmann::json* answer) {
  const Checkpoint from = checkpointer_.Get(checkpoint_id);
  switch (from.info.status) {
    case CheckpointStatus::kInterrupted:
      if (answer == nullptr) {
        throw InputError(Describe(from.info) + " waits for an answer; give one to resume from it");
      }
      break;
    case CheckpointStatus::kPending:
      if (answer != nullptr) {
        throw InputError(Describe(from.info) + " is not interrupted and takes no answer");
      }
      break;
    case CheckpointStatus::kEnded:
    case CheckpointStatus::kStepCap:
      if (answer != nullptr) {
        throw InputError(Describe(from.info) + " is not interrupted and takes no answer");
      }
      RestoreWorld(from);
      return OutcomeOf(from, 0);
  }
  RestoreWorld(from);
  return RunFrom(from, answer);
}

RunOutcome Runner::Continue(const std::string& thread_id) {
  const Checkpoint latest = checkpointer_.Latest(thread_id);
  RestoreWorld(latest);
  if (latest.info.status != CheckpointStatus::kPending) return OutcomeOf(latest, 0);
  return RunFrom(latest, nullptr);
}

RunOutcome Runner::RunFrom(const Checkpoint& from, const nlohmann::json* answer) {
  if (!graph_.HasNode(from.info.node)) {
    throw GraphError(Describe(from.info) + " is at node '" + from.info.node + "', which this graph does not have");
  }
  nlohmann::json state = from.state;
  std::string node = from.info.node;
  std::int64_t parent = from.info.checkpoint_id;
  int step_count = from.info.step_count;
  int steps_taken = 0;
  const nlohmann::json* resume_value = answer;
  while (true) {
    NewCheckpoint next;
    next.thread_id = from.info.thread_id;
    next.parent_id = parent;
    if (step_count >= step_cap_) {
      // Only reachable when resuming an interrupted node at the cap: record the stop, run nothing.
      next.node = node;
      next.status = CheckpointStatus::kStepCap;
      next.state = state;
      next.world_snapshot = SaveWorld();
      next.step_count = step_count;
      const std::int64_t id = checkpointer_.Append(next);
      return RunOutcome{RunStatus::kStepCap, next.thread_id, id, node, state, nullptr, steps_taken, step_count};
    }
    nlohmann::json working = state;  // a node that throws leaves the last checkpoint's state alone
    NodeResult result = graph_.RunNode(node, working, resume_value);
    resume_value = nullptr;
    ++step_count;
    ++steps_taken;
    if (result.interrupt.has_value()) {
      next.node = node;
      next.status = CheckpointStatus::kInterrupted;
      next.interrupt = std::move(*result.interrupt);
      if (next.interrupt.is_null()) next.interrupt = nlohmann::json::object();  // null means "none" in the store
    } else if (result.next == kEnd) {
      next.node = kEnd;
      next.status = CheckpointStatus::kEnded;
    } else {
      next.node = result.next;
      next.status = step_count >= step_cap_ ? CheckpointStatus::kStepCap : CheckpointStatus::kPending;
    }
    next.state = std::move(working);
    next.world_snapshot = SaveWorld();
    next.step_count = step_count;
    const std::int64_t id = checkpointer_.Append(next);
    if (next.status != CheckpointStatus::kPending) {
      return RunOutcome{RunStatusOf(next.status), next.thread_id, id,        next.node, std::move(next.state),
                        std::move(next.interrupt), steps_taken,    step_count};
    }
    state = std::move(next.state);
    node = next.node;
    parent = id;
  }
}

RunOutcome Runner::OutcomeOf(const Checkpoint& checkpoint, int steps_taken) const {
  return RunOutcome{RunStatusOf(checkpoint.info.status), checkpoint.info.thread_id, checkpoint.info.checkpoint_id,
                    checkpoint.info.node,                checkpoint.state,          checkpoint.interrupt,
                    steps_taken,                         checkpoint.info.step_count};
}

void Runner::RestoreWorld(const Checkpoint& checkpoint) {
  if (snapshotter_ != nullptr && checkpoint.world_snapshot.has_value()) {
    snapshotter_->Restore(*checkpoint.world_snapshot);
  }
}

std::optional<std::string> Runner::SaveWorld() {
  if (snapshotter_ == nullptr) return std::nullopt;
  return snapshotter_->Save();
}

}  // namespace kecra::graph
