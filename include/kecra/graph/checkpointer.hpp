// The checkpoint store of the state-graph engine: every step of every thread in SQLite, so a run
// can be listed, shown, rewound (a new branch from any earlier checkpoint) and resumed after the
// process died. Rows are only ever inserted: history is never deleted or rewritten.
//
// Schema (one file, WAL journal, synchronous=FULL, every write in its own transaction):
//   graph_checkpoints(
//     checkpoint_id  INTEGER PRIMARY KEY,          -- increasing; also the order of History
//     thread_id      TEXT NOT NULL,
//     parent_id      INTEGER NULL REFERENCES graph_checkpoints(checkpoint_id),  -- NULL: first
//     node           TEXT NOT NULL,   -- the node that runs next, or that is interrupted;
//                                     -- "__end__" once the run ended
//     status         TEXT NOT NULL,   -- pending | interrupted | ended | step_cap
//     state          TEXT NOT NULL,   -- the graph state, JSON
//     interrupt      TEXT NULL,       -- the interrupt payload, JSON (only when interrupted)
//     world_snapshot BLOB NULL,       -- WorldSnapshotter::Save() bytes (NULL without one)
//     step_count     INTEGER NOT NULL,-- node executions on this branch since Start
//     created_at     TEXT NOT NULL)   -- UTC, ISO 8601 with milliseconds
//   index graph_checkpoints_thread(thread_id, checkpoint_id)
//   graph_threads(thread_id TEXT PRIMARY KEY, metadata TEXT /*JSON object*/, created_at TEXT)
//                                    -- since version 2: what a caller says about a thread
//   graph_meta(name TEXT PRIMARY KEY, value TEXT)   -- "schema_version" = 2
// The schema is applied through kecra::sqlite::Database::Migrate (version 1 is the checkpoints
// table; version 2 adds graph_threads).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace kecra::sqlite {
class Database;
}  // namespace kecra::sqlite

namespace kecra::graph {

// Where a thread stands at a checkpoint.
enum class CheckpointStatus {
  kPending,      // `node` runs next
  kInterrupted,  // `node` paused at a human checkpoint and waits for an answer
  kEnded,        // the run reached the end
  kStepCap,      // the run was stopped by the step cap; `node` would have run next
};

// "pending", "interrupted", "ended" or "step_cap".
const char* CheckpointStatusName(CheckpointStatus status);
// Parses the names above; throws kecra::InputError naming the text otherwise.
CheckpointStatus ParseCheckpointStatus(std::string_view text);

// A checkpoint without its (possibly large) state and snapshot, for listings.
struct CheckpointInfo {
  std::int64_t checkpoint_id = 0;
  std::optional<std::int64_t> parent_id;  // empty for the first checkpoint of a thread
  std::string thread_id;
  std::string node;
  CheckpointStatus status = CheckpointStatus::kPending;
  int step_count = 0;
  std::string created_at;  // UTC, ISO 8601
};

// A whole checkpoint.
struct Checkpoint {
  CheckpointInfo info;
  nlohmann::json state;                       // the graph state after the step
  nlohmann::json interrupt;                   // the payload when interrupted, otherwise null
  std::optional<std::string> world_snapshot;  // bytes from WorldSnapshotter::Save, if any
};

// What the runner writes; the store assigns checkpoint_id and created_at.
struct NewCheckpoint {
  std::string thread_id;
  std::optional<std::int64_t> parent_id;
  std::string node;
  CheckpointStatus status = CheckpointStatus::kPending;
  nlohmann::json state;
  nlohmann::json interrupt;  // null unless status is kInterrupted
  std::optional<std::string> world_snapshot;
  int step_count = 0;
};

// A SQLite checkpoint file. Safe to use from several threads (one connection behind a mutex)
// and several processes (WAL journal, busy timeout). A row that cannot be read back (bad JSON,
// unknown status) is reported as kecra::Error naming the checkpoint; nothing is ever deleted.
class Checkpointer {
 public:
  // Opens or creates the store at `path` (":memory:" for a private in-memory one; otherwise the
  // folder must exist). Throws kecra::StorageError (a kecra::Error) naming the file and SQLite's
  // message, also when the file is not a SQLite database or was written by a newer schema version.
  explicit Checkpointer(const std::filesystem::path& path);
  ~Checkpointer();
  Checkpointer(const Checkpointer&) = delete;
  Checkpointer& operator=(const Checkpointer&) = delete;

  // Inserts a checkpoint in one transaction and returns its id. Throws kecra::InputError when
  // the thread id is empty or the parent does not exist or belongs to another thread.
  std::int64_t Append(const NewCheckpoint& checkpoint);
  // Every checkpoint of the thread, all branches, ordered by id (parents come before children).
  // Throws kecra::InputError "thread 'x' has no checkpoints" for an unknown thread.
  std::vector<CheckpointInfo> History(const std::string& thread_id);
  // The checkpoint with that id; throws kecra::InputError "checkpoint 42 does not exist".
  Checkpoint Get(std::int64_t checkpoint_id);
  // The newest checkpoint of the thread (the tip of its newest branch); InputError if unknown.
  Checkpoint Latest(const std::string& thread_id);
  // True when the thread has at least one checkpoint.
  bool HasThread(const std::string& thread_id);
  // The thread ids in the store, in the order their first checkpoint was written.
  std::vector<std::string> Threads();
  // The ids from the thread's first checkpoint down to `checkpoint_id` (the branch it is on).
  std::vector<std::int64_t> Lineage(std::int64_t checkpoint_id);
  // Stores what the caller says about a thread (a JSON object: e.g. the scenario it runs in),
  // replacing what was stored; the thread need not have checkpoints yet. Throws InputError for
  // an empty id or a value that is not an object.
  void SetThreadMetadata(const std::string& thread_id, const nlohmann::json& metadata);
  // Removes the metadata of a thread that has no checkpoints (one that never started); throws
  // InputError for a thread with checkpoints, whose metadata stays with its history.
  void ForgetThreadMetadata(const std::string& thread_id);
  // The thread's metadata, or nothing when none was stored.
  std::optional<nlohmann::json> ThreadMetadata(const std::string& thread_id);
  // The file this store was opened on.
  const std::filesystem::path& path() const { return path_; }

 private:
  Checkpoint GetLocked(std::int64_t checkpoint_id);
  std::filesystem::path path_;
  std::unique_ptr<sqlite::Database> db_;
  std::mutex mutex_;  // guards db_
};

}  // namespace kecra::graph
