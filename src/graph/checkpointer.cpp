#include "kecra/graph/checkpointer.hpp"

#include <sqlite3.h>

#include "kecra/core/enum_names.hpp"
#include "kecra/core/error.hpp"

namespace kecra::graph {
namespace {

constexpr int kSchemaVersion = 1;  // layout of the graph_checkpoints table
constexpr int kBusyTimeoutMs = 30000;

std::string Where(const std::filesystem::path& path) { return "checkpoint store " + path.string(); }

// A prepared statement that finalises itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::filesystem::path& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr) != SQLITE_OK) {
      throw Error(Where(path) + ": cannot prepare '" + sql + "': " + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void BindText(int index, const std::string& text) {
    sqlite3_bind_text(statement_, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  }
  void BindInt(int index, std::int64_t value) { sqlite3_bind_int64(statement_, index, value); }
  void BindNull(int index) { sqlite3_bind_null(statement_, index); }
  void BindBlob(int index, const std::string& bytes) {
    sqlite3_bind_blob64(statement_, index, bytes.data(), bytes.size(), SQLITE_TRANSIENT);
  }
  // sqlite3_step; true while a row is available.
  bool Step() {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw Error(Where(path_) + ": " + sqlite3_errmsg(db_));
  }
  bool IsNull(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }
  std::string Text(int column) const {
    const unsigned char* text = sqlite3_column_text(statement_, column);
    return text != nullptr ? std::string(reinterpret_cast<const char*>(text),
                                         static_cast<std::size_t>(sqlite3_column_bytes(statement_, column)))
                           : std::string();
  }
  std::string Blob(int column) const {
    const void* bytes = sqlite3_column_blob(statement_, column);
    const int size = sqlite3_column_bytes(statement_, column);
    return bytes != nullptr ? std::string(static_cast<const char*>(bytes), static_cast<std::size_t>(size))
                            : std::string();
  }
  std::int64_t Int(int column) const { return sqlite3_column_int64(statement_, column); }

 private:
  sqlite3* db_;
  const std::filesystem::path& path_;
  sqlite3_stmt* statement_ = nullptr;
};

void Execute(sqlite3* db, const char* sql, const std::filesystem::path& path) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    std::string text = message != nullptr ? message : sqlite3_errmsg(db);
    sqlite3_free(message);
    throw Error(Where(path) + ": '" + sql + "' failed: " + text);
  }
}

// BEGIN IMMEDIATE ... COMMIT; rolls back when left without Commit.
class Transaction {
 public:
  Transaction(sqlite3* db, const std::filesystem::path& path) : db_(db), path_(path) {
    Execute(db_, "BEGIN IMMEDIATE", path_);
  }
  ~Transaction() {
    if (!committed_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void Commit() {
    Execute(db_, "COMMIT", path_);
    committed_ = true;
  }

 private:
  sqlite3* db_;
  const std::filesystem::path& path_;
  bool committed_ = false;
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
  const int rc = sqlite3_open_v2(path.string().c_str(), &db_,
                                 SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw Error("cannot open the " + Where(path) + ": " + message);
  }
  try {
    sqlite3_busy_timeout(db_, kBusyTimeoutMs);
    Execute(db_, "PRAGMA journal_mode=WAL", path_);
    Execute(db_, "PRAGMA synchronous=FULL", path_);
    Execute(db_, "PRAGMA foreign_keys=ON", path_);
    Transaction transaction(db_, path_);
    Execute(db_,
            "CREATE TABLE IF NOT EXISTS graph_meta(name TEXT PRIMARY KEY, value TEXT NOT NULL);"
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
            "CREATE INDEX IF NOT EXISTS graph_checkpoints_thread ON graph_checkpoints(thread_id, checkpoint_id);",
            path_);
    {
      Statement insert(db_, "INSERT OR IGNORE INTO graph_meta(name, value) VALUES('schema_version', ?)", path_);
      insert.BindText(1, std::to_string(kSchemaVersion));
      insert.Step();
    }
    transaction.Commit();
    Statement select(db_, "SELECT value FROM graph_meta WHERE name = 'schema_version'", path_);
    const std::string version = select.Step() ? select.Text(0) : std::string();
    if (version != std::to_string(kSchemaVersion)) {
      throw Error(Where(path_) + " has schema version '" + version + "', this build reads version " +
                  std::to_string(kSchemaVersion) + "; use another file");
    }
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

Checkpointer::~Checkpointer() { sqlite3_close(db_); }

std::int64_t Checkpointer::Append(const NewCheckpoint& checkpoint) {
  if (checkpoint.thread_id.empty()) throw InputError("a checkpoint needs a thread id");
  if (checkpoint.node.empty()) {
    throw InputError("a checkpoint of thread '" + checkpoint.thread_id + "' needs a node name");
  }
  const std::string state = DumpColumn(checkpoint.state, "state", checkpoint);
  const std::string interrupt =
      checkpoint.interrupt.is_null() ? std::string() : DumpColumn(checkpoint.interrupt, "interrupt", checkpoint);
  std::lock_guard<std::mutex> lock(mutex_);
  Transaction transaction(db_, path_);
  if (checkpoint.parent_id.has_value()) {
    Statement parent(db_, "SELECT thread_id FROM graph_checkpoints WHERE checkpoint_id = ?", path_);
    parent.BindInt(1, *checkpoint.parent_id);
    if (!parent.Step()) {
      throw InputError("parent checkpoint " + std::to_string(*checkpoint.parent_id) + " does not exist");
    }
    if (parent.Text(0) != checkpoint.thread_id) {
      throw InputError("parent checkpoint " + std::to_string(*checkpoint.parent_id) + " belongs to thread '" +
                       parent.Text(0) + "', not to thread '" + checkpoint.thread_id + "'");
    }
  }
  Statement insert(db_,
                   "INSERT INTO graph_checkpoints(thread_id, parent_id, node, status, state, interrupt,"
                   " world_snapshot, step_count) VALUES(?, ?, ?, ?, ?, ?, ?, ?)",
                   path_);
  insert.BindText(1, checkpoint.thread_id);
  if (checkpoint.parent_id.has_value()) {
    insert.BindInt(2, *checkpoint.parent_id);
  } else {
    insert.BindNull(2);
  }
  insert.BindText(3, checkpoint.node);
  insert.BindText(4, CheckpointStatusName(checkpoint.status));
  insert.BindText(5, state);
  if (checkpoint.interrupt.is_null()) {
    insert.BindNull(6);
  } else {
    insert.BindText(6, interrupt);
  }
  if (checkpoint.world_snapshot.has_value()) {
    insert.BindBlob(7, *checkpoint.world_snapshot);
  } else {
    insert.BindNull(7);
  }
  insert.BindInt(8, checkpoint.step_count);
  insert.Step();
  const std::int64_t id = sqlite3_last_insert_rowid(db_);
  transaction.Commit();
  return id;
}

std::vector<CheckpointInfo> Checkpointer::History(const std::string& thread_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string sql = std::string("SELECT ") + kInfoColumns +
                          " FROM graph_checkpoints WHERE thread_id = ? ORDER BY checkpoint_id";
  Statement select(db_, sql.c_str(), path_);
  select.BindText(1, thread_id);
  std::vector<CheckpointInfo> history;
  while (select.Step()) history.push_back(ReadInfo(select, path_));
  if (history.empty()) throw InputError("thread '" + thread_id + "' has no checkpoints in " + path_.string());
  return history;
}

Checkpoint Checkpointer::GetLocked(std::int64_t checkpoint_id) {
  const std::string sql = std::string("SELECT ") + kInfoColumns +
                          ", state, interrupt, world_snapshot FROM graph_checkpoints WHERE checkpoint_id = ?";
  Statement select(db_, sql.c_str(), path_);
  select.BindInt(1, checkpoint_id);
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

Checkpoint Checkpointer::Get(std::int64_t checkpoint_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  return GetLocked(checkpoint_id);
}

Checkpoint Checkpointer::Latest(const std::string& thread_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement select(db_, "SELECT max(checkpoint_id) FROM graph_checkpoints WHERE thread_id = ?", path_);
  select.BindText(1, thread_id);
  if (!select.Step() || select.IsNull(0)) {
    throw InputError("thread '" + thread_id + "' has no checkpoints in " + path_.string());
  }
  return GetLocked(select.Int(0));
}

bool Checkpointer::HasThread(const std::string& thread_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement select(db_, "SELECT 1 FROM graph_checkpoints WHERE thread_id = ? LIMIT 1", path_);
  select.BindText(1, thread_id);
  return select.Step();
}

std::vector<std::string> Checkpointer::Threads() {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement select(db_,
                   "SELECT thread_id FROM graph_checkpoints GROUP BY thread_id ORDER BY min(checkpoint_id)",
                   path_);
  std::vector<std::string> threads;
  while (select.Step()) threads.push_back(select.Text(0));
  return threads;
}

std::vector<std::int64_t> Checkpointer::Lineage(std::int64_t checkpoint_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::int64_t> lineage;
  std::optional<std::int64_t> current = checkpoint_id;
  while (current.has_value()) {
    Statement parent(db_, "SELECT parent_id FROM graph_checkpoints WHERE checkpoint_id = ?", path_);
    parent.BindInt(1, *current);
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
