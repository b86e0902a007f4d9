#include "kecra/graph/checkpointer.hpp"

#include "kecra/core/enum_names.hpp"
#include "kecra/core/error.hpp"
#include "kecra/core/sqlite.hpp"
#include "kecra/core/stage_clock.hpp"

namespace kecra::graph {
namespace {

using sqlite::Statement;
using sqlite::Transaction;

std::string Where(const std::filesystem::path& path) { return "checkpoint store " + path.string(); }

// The history of the schema; graph_meta records the newest step a file has had.
const std::vector<sqlite::Migration> kMigrations = {
    {1,
     "CREATE TABLE IF NOT EXISTS graph_checkpoints("
     "  checkpoint_id INTEGER PRIMARY KEY,"
     "  thread_id TEXT NOT NULL,"
     "  parent_id INTEGER NULL REFERENCES graph_checkpoints(checkpoint_id),"
     "  node TEXT NOT NULL,"
     "  status TEXT NOT NULL,"
     "  state TEXT NOT NULL,"
     "  interrupt TEXT NULL,"
     "  world_snapshot BLOB NULL,"
     "  step_count INTEGER NOT NULL,"
     "  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')));"
     "CREATE INDEX IF NOT EXISTS graph_checkpoints_thread ON graph_checkpoints(thread_id, checkpoint_id);"},
    {2,
     "CREATE TABLE IF NOT EXISTS graph_threads("
     "  thread_id TEXT PRIMARY KEY,"
     "  metadata TEXT NOT NULL,"
     "  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')));"},
};

constexpr const char* kInfoColumns =
    "checkpoint_id, parent_id, thread_id, node, status, step_count, created_at";

CheckpointInfo ReadInfo(const Statement& row, const std::filesystem::path& path) {
  CheckpointInfo info;
  info.checkpoint_id = row.Int(0);
  if (!row.IsNull(1)) info.parent_id = row.Int(1);
  info.thread_id = row.Text(2);
  info.node = row.Text(3);
  const std::string status = row.Text(4);
  try {
    info.status = ParseCheckpointStatus(status);
  } catch (const InputError&) {
    throw Error(Where(path) + ": checkpoint " + std::to_string(info.checkpoint_id) + " of thread '" +
                info.thread_id + "' is corrupt: unknown status '" + status +
                "' (expected pending, interrupted, ended or step_cap)");
  }
  info.step_count = static_cast<int>(row.Int(5));
  info.created_at = row.Text(6);
  return info;
}

nlohmann::json ParseColumn(const std::string& text, const char* column, const CheckpointInfo& info,
                           const std::filesystem::path& path) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    const std::string preview = text.size() > 60 ? text.substr(0, 60) + "..." : text;
    throw Error(Where(path) + ": checkpoint " + std::to_string(info.checkpoint_id) + " of thread '" +
                info.thread_id + "' is corrupt: its " + column + " is not valid JSON ('" + preview +
                "'): " + error.what());
  }
}

std::string DumpColumn(const nlohmann::json& value, const char* column, const NewCheckpoint& checkpoint) {
  try {
    return value.dump();
  } catch (const nlohmann::json::exception& error) {
    throw InputError("cannot checkpoint thread '" + checkpoint.thread_id + "' at node '" + checkpoint.node +
                     "': its " + column + " cannot be written as JSON: " + error.what());
  }
}

}  // namespace

namespace {

constexpr EnumName<CheckpointStatus> kCheckpointStatusNames[] = {{CheckpointStatus::kPending, "pending"},
                                                                 {CheckpointStatus::kInterrupted, "interrupted"},
                                                                 {CheckpointStatus::kEnded, "ended"},
                                                                 {CheckpointStatus::kStepCap, "step_cap"}};
static_assert(IsCompleteTable(kCheckpointStatusNames));

}  // namespace

const char* CheckpointStatusName(CheckpointStatus status) { return NameOf(kCheckpointStatusNames, status); }

CheckpointStatus ParseCheckpointStatus(std::string_view text) {
  if (const auto status = ValueOf(kCheckpointStatusNames, text)) return *status;
  throw InputError("unknown checkpoint status '" + std::string(text) + "' (expected " +
                   NameList(kCheckpointStatusNames) + ")");
}

Checkpointer::Checkpointer(const std::filesystem::path& path) : path_(path) {
  db_ = std::make_unique<sqlite::Database>(path, "checkpoint store");
  db_->Exec("PRAGMA synchronous=FULL");
  db_->Exec("PRAGMA foreign_keys=ON");
  db_->Migrate("graph_meta", kMigrations);
}

Checkpointer::~Checkpointer() = default;

std::int64_t Checkpointer::Append(const NewCheckpoint& checkpoint) {
  const StageTimer timer(Stage::kDatabase);
  if (checkpoint.thread_id.empty()) throw InputError("a checkpoint needs a thread id");
  if (checkpoint.node.empty()) {
    throw InputError("a checkpoint of thread '" + checkpoint.thread_id + "' needs a node name");
  }
  const std::string state = DumpColumn(checkpoint.state, "state", checkpoint);
  const std::string interrupt =
      checkpoint.interrupt.is_null() ? std::string() : DumpColumn(checkpoint.interrupt, "interrupt", checkpoint);
  std::lock_guard<std::mutex> lock(mutex_);
  Transaction transaction(*db_);
  if (checkpoint.parent_id.has_value()) {
    Statement parent(*db_, "SELECT thread_id FROM graph_checkpoints WHERE checkpoint_id = ?");
    parent.Bind(1, *checkpoint.parent_id);
    if (!parent.Step()) {
      throw InputError("parent checkpoint " + std::to_string(*checkpoint.parent_id) + " does not exist");
    }
    if (parent.Text(0) != checkpoint.thread_id) {
      throw InputError("parent checkpoint " + std::to_string(*checkpoint.parent_id) + " belongs to thread '" +
                       parent.Text(0) + "', not to thread '" + checkpoint.thread_id + "'");
    }
  }
  Statement insert(*db_,
                   "INSERT INTO graph_checkpoints(thread_id, parent_id, node, status, state, interrupt,"
                   " world_snapshot, step_count) VALUES(?, ?, ?, ?, ?, ?, ?, ?)");
  insert.Bind(1, checkpoint.thread_id);
  if (checkpoint.parent_id.has_value()) {
    insert.Bind(2, *checkpoint.parent_id);
  } else {
    insert.BindNull(2);
  }
  insert.Bind(3, checkpoint.node);
  insert.Bind(4, CheckpointStatusName(checkpoint.status));
  insert.Bind(5, state);
  if (checkpoint.interrupt.is_null()) {
    insert.BindNull(6);
  } else {
    insert.Bind(6, interrupt);
  }
  if (checkpoint.world_snapshot.has_value()) {
    insert.BindBlob(7, checkpoint.world_snapshot->data(), checkpoint.world_snapshot->size());
  } else {
    insert.BindNull(7);
  }
  insert.Bind(8, static_cast<std::int64_t>(checkpoint.step_count));
  insert.Step();
  const std::int64_t id = db_->LastInsertId();
  transaction.Commit();
  return id;
}

std::vector<CheckpointInfo> Checkpointer::History(const std::string& thread_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string sql = std::string("SELECT ") + kInfoColumns +
                          " FROM graph_checkpoints WHERE thread_id = ? ORDER BY checkpoint_id";
  Statement select(*db_, sql);
  select.Bind(1, thread_id);
  std::vector<CheckpointInfo> history;
  while (select.Step()) history.push_back(ReadInfo(select, path_));
  if (history.empty()) throw InputError("thread '" + thread_id + "' has no checkpoints in " + path_.string());
  return history;
}

Checkpoint Checkpointer::GetLocked(std::int64_t checkpoint_id) {
  const std::string sql = std::string("SELECT ") + kInfoColumns +
                          ", state, interrupt, world_snapshot FROM graph_checkpoints WHERE checkpoint_id = ?";
  Statement select(*db_, sql);
  select.Bind(1, checkpoint_id);
  if (!select.Step()) {
    throw InputError("checkpoint " + std::to_string(checkpoint_id) + " does not exist in " + path_.string());
  }
  Checkpoint checkpoint;
  checkpoint.info = ReadInfo(select, path_);
  checkpoint.state = ParseColumn(select.Text(7), "state", checkpoint.info, path_);
  if (!select.IsNull(8)) checkpoint.interrupt = ParseColumn(select.Text(8), "interrupt", checkpoint.info, path_);
  if (!select.IsNull(9)) checkpoint.world_snapshot = select.Blob(9);
  if (checkpoint.info.status == CheckpointStatus::kInterrupted && checkpoint.interrupt.is_null()) {
    throw Error(Where(path_) + ": checkpoint " + std::to_string(checkpoint_id) + " of thread '" +
                checkpoint.info.thread_id + "' is corrupt: it is interrupted but has no interrupt payload");
  }
  return checkpoint;
}

void Checkpointer::SetThreadMetadata(const std::string& thread_id, const nlohmann::json& metadata) {
  if (thread_id.empty()) throw InputError("thread metadata needs a thread id");
  if (!metadata.is_object()) {
    throw InputError("the metadata of thread '" + thread_id + "' must be a JSON object, not " + metadata.type_name());
  }
  const std::string text = metadata.dump();
  std::lock_guard<std::mutex> lock(mutex_);
  Transaction transaction(*db_);
  Statement insert(*db_,
                   "INSERT INTO graph_threads(thread_id, metadata) VALUES(?, ?)"
                   " ON CONFLICT(thread_id) DO UPDATE SET metadata = excluded.metadata");
  insert.Bind(1, thread_id).Bind(2, text);
  insert.Step();
  transaction.Commit();
}

void Checkpointer::ForgetThreadMetadata(const std::string& thread_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Transaction transaction(*db_);
  Statement count(*db_, "SELECT count(*) FROM graph_checkpoints WHERE thread_id = ?");
  count.Bind(1, thread_id);
  if (count.Step() && count.Int(0) > 0) {
    throw InputError("the metadata of thread '" + thread_id + "' stays: the thread has " + std::to_string(count.Int(0)) +
                     " checkpoints in " + path_.string());
  }
  Statement remove(*db_, "DELETE FROM graph_threads WHERE thread_id = ?");
  remove.Bind(1, thread_id);
  remove.Step();
  transaction.Commit();
}

std::optional<nlohmann::json> Checkpointer::ThreadMetadata(const std::string& thread_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement select(*db_, "SELECT metadata FROM graph_threads WHERE thread_id = ?");
  select.Bind(1, thread_id);
  if (!select.Step()) return std::nullopt;
  const std::string text = select.Text(0);
  nlohmann::json metadata = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!metadata.is_object()) {
    throw Error(Where(path_) + ": the metadata of thread '" + thread_id + "' is corrupt (not a JSON object: '" +
                text.substr(0, 60) + "')");
  }
  return metadata;
}

Checkpoint Checkpointer::Get(std::int64_t checkpoint_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  return GetLocked(checkpoint_id);
}

Checkpoint Checkpointer::Latest(const std::string& thread_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement select(*db_, "SELECT max(checkpoint_id) FROM graph_checkpoints WHERE thread_id = ?");
  select.Bind(1, thread_id);
  if (!select.Step() || select.IsNull(0)) {
    throw InputError("thread '" + thread_id + "' has no checkpoints in " + path_.string());
  }
  return GetLocked(select.Int(0));
}

bool Checkpointer::HasThread(const std::string& thread_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement select(*db_, "SELECT 1 FROM graph_checkpoints WHERE thread_id = ? LIMIT 1");
  select.Bind(1, thread_id);
  return select.Step();
}

std::vector<std::string> Checkpointer::Threads() {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement select(*db_,
                   "SELECT thread_id FROM graph_checkpoints GROUP BY thread_id ORDER BY min(checkpoint_id)");
  std::vector<std::string> threads;
  while (select.Step()) threads.push_back(select.Text(0));
  return threads;
}

std::vector<std::int64_t> Checkpointer::Lineage(std::int64_t checkpoint_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::int64_t> lineage;
  std::optional<std::int64_t> current = checkpoint_id;
  while (current.has_value()) {
    Statement parent(*db_, "SELECT parent_id FROM graph_checkpoints WHERE checkpoint_id = ?");
    parent.Bind(1, *current);
    if (!parent.Step()) {
      if (lineage.empty()) {
        throw InputError("checkpoint " + std::to_string(checkpoint_id) + " does not exist in " + path_.string());
      }
      throw Error(Where(path_) + ": checkpoint " + std::to_string(lineage.back()) + " names parent " +
                  std::to_string(*current) + ", which does not exist");
    }
    lineage.push_back(*current);
    if (parent.IsNull(0)) {
      current.reset();
    } else {
      const std::int64_t next = parent.Int(0);
      if (next >= *current) {  // ids grow from parent to child; anything else is a loop
        throw Error(Where(path_) + ": checkpoint " + std::to_string(*current) + " names parent " +
                    std::to_string(next) + ", which is not older");
      }
      current = next;
    }
  }
  return std::vector<std::int64_t>(lineage.rbegin(), lineage.rend());
}

}  // namespace kecra::graph
