// The operator console behind `kecra serve`: the agent's threads driven one request at a time
// (start, answer, rewind, continue), read back from the checkpoint store (state, review, history,
// the goal judged when an episode ends), and the scene rendered at any checkpoint. No HTTP here:
// every call takes and gives JSON in docs/console.md's shapes and throws ApiError for bad requests.
//
// Threading: episode steps run on one agent worker thread, queued in arrival order; checkpoint
// images on a viewer worker with a world and GL context of its own. A thread has at most one
// step queued or running; asking for another while it is busy is ApiError 409. Every call is safe
// from any number of HTTP threads.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/graph/checkpointer.hpp"
#include "kecra/graph/runner.hpp"
#include "kecra/harness/cell.hpp"

namespace kecra::server {

class JobWorker;

struct ConsoleOptions {
  std::string scenario = "default";  // new threads' default scenario: a name under scenarios/, or a file
  std::uint64_t layout_seed = 0;     // new threads' default layout seed
  // The default mode of new threads, perception, and the long-term memory of the full mode (null:
  // the server has none, and threads in the full mode are refused).
  harness::CellOptions cell;
  std::filesystem::path image_dir = "kecra_console_images";  // rendered checkpoint images (a cache)
  std::string model;  // the chat model as it describes itself (for /api/info)
};

// Limits on what a request may carry.
inline constexpr std::size_t kMaxInstructionBytes = 2000;
inline constexpr std::size_t kMaxCorrectionBytes = 4000;
inline constexpr int kMaxLiveCells = 8;  // threads kept ready in memory; others are rebuilt on use

class Console {
 public:
  // Serves the threads of `bench`'s checkpoint store (which must outlive the console). Loads the
  // default scenario and lists the scenarios that share its scene model. Throws InputError for a
  // scenario that cannot be loaded or a bad default mode.
  Console(harness::Workbench& bench, ConsoleOptions options);
  // Waits for the step in progress and the queued ones.
  ~Console();
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  // {"scenario", "scenarios", "modes", "mode", "model"}.
  nlohmann::json Info() const;
  // {"threads": [SUMMARY...]}, newest first.
  nlohmann::json Threads();
  // Starts a thread ({"instruction", "scenario"?, "mode"?, "seed"?}) and returns its THREAD once
  // the agent waits at its first checkpoint. ApiError 400 for a bad field or an instruction
  // that names nothing on the table (nothing is stored then).
  nlohmann::json Start(const nlohmann::json& request);
  // THREAD: summary, review, history, state, outcome. ApiError 404 for an unknown thread.
  nlohmann::json Thread(const std::string& thread_id);
  // SUMMARY alone (cheap: what the event stream compares).
  nlohmann::json Summary(const std::string& thread_id);
  // One checkpoint of the thread: its history row, review (if it waited) and state.
  nlohmann::json Checkpoint(const std::string& thread_id, std::int64_t checkpoint_id);
  // Queues the operator's answer ({"approve": true} or {"correction": "..."}) to the thread's
  // waiting checkpoint; 409 when busy or not waiting.
  nlohmann::json Answer(const std::string& thread_id, const nlohmann::json& request);
  // Queues a new branch from an earlier checkpoint ({"checkpoint_id", "approve"? | "correction"?}).
  nlohmann::json Rewind(const std::string& thread_id, const nlohmann::json& request);
  // Queues running on from a pending checkpoint the server stopped at (it died mid-step).
  nlohmann::json Continue(const std::string& thread_id);
  // The PNG file of the scene at the checkpoint (rendered once, then kept in image_dir), with
  // perception's detections drawn over it when `detections`. 404 for another thread's checkpoint
  // or one without a world snapshot.
  std::filesystem::path Image(const std::string& thread_id, std::int64_t checkpoint_id, bool detections);
  // The thread's checkpoints with ids above `after`, in order (for the event stream).
  std::vector<graph::CheckpointInfo> CheckpointsAfter(const std::string& thread_id, std::int64_t after);

 private:
  struct Live;
  struct Viewer;
  struct Digest;

  // The live record of a thread (made from its metadata on first use); requires mutex_.
  Live& LiveLocked(const std::string& thread_id);
  // Throws ApiError 404 unless the store has the thread.
  void RequireThread(const std::string& thread_id);
  // The checkpoint, which must be the thread's (ApiError 404 otherwise).
  graph::Checkpoint CheckpointOfThread(const std::string& thread_id, std::int64_t checkpoint_id);
  // Marks the thread busy (409 if it is, or whatever `check`, run under the lock, throws) and
  // queues `step` on the agent worker with the thread's cell. Returns {"accepted": true,
  // "thread": SUMMARY}.
  nlohmann::json Queue(const std::string& thread_id, const std::function<void()>& check, const std::string& activity,
                       std::function<graph::RunOutcome(harness::Cell&)> step);
  // The thread's cell, built for its scenario, mode and seed when not in memory (agent worker only).
  harness::Cell& CellFor(const std::string& thread_id);
  // After a step: when it ended the episode, the goal judged on the cell's world, kept in the
  // thread's metadata by checkpoint (agent worker only).
  void JudgeIfEnded(const std::string& thread_id, harness::Cell& cell, const graph::RunOutcome& outcome);
  const scenario::Scenario& ScenarioNamed(const std::string& name);
  // The following require mutex_.
  nlohmann::json SummaryOf(const std::string& thread_id, const std::vector<graph::CheckpointInfo>& history);
  const Digest& DigestOf(std::int64_t checkpoint_id);
  nlohmann::json HistoryRow(const graph::CheckpointInfo& info, bool on_branch);

  harness::Workbench& bench_;
  graph::Checkpointer& checkpoints_;
  ConsoleOptions options_;
  std::string default_scenario_;           // its name
  std::vector<std::string> scenario_names_;  // what threads may ask for
  std::map<std::string, std::filesystem::path> scenario_files_;

  std::mutex mutex_;  // guards everything below
  std::map<std::string, std::unique_ptr<scenario::Scenario>> scenarios_;
  std::map<std::string, std::unique_ptr<Live>> live_;
  std::map<std::int64_t, std::unique_ptr<Digest>> digests_;  // checkpoints are immutable: kept forever
  std::uint64_t use_counter_ = 0;

  std::unique_ptr<Viewer> viewer_;
  // Declared last: destroyed first, so that the jobs it runs still find everything above.
  std::unique_ptr<JobWorker> viewer_worker_;
  std::unique_ptr<JobWorker> agent_worker_;
};

}  // namespace kecra::server
