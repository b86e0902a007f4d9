// The SQLite checkpoint store on its own: writes, listings, bad ids, corrupt rows.
#include "kecra/graph/checkpointer.hpp"

#include <sqlite3.h>

#include <gtest/gtest.h>

#include "kecra/core/error.hpp"
#include "test_support.hpp"

namespace kecra::graph {
namespace {

using testing::FreshTempDir;

NewCheckpoint Row(const std::string& thread, std::optional<std::int64_t> parent, const std::string& node,
                  int steps) {
  NewCheckpoint row;
  row.thread_id = thread;
  row.parent_id = parent;
  row.node = node;
  row.state = {{"steps", steps}, {"text", "caf\u00e9 \"quoted\""}};
  row.step_count = steps;
  return row;
}

// Runs one SQL statement on the file behind the store's back.
void RawSql(const std::filesystem::path& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.string().c_str(), &db), SQLITE_OK);
  char* message = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message);
  EXPECT_EQ(rc, SQLITE_OK) << (message != nullptr ? message : "");
  sqlite3_free(message);
  sqlite3_close(db);
}

TEST(Checkpointer, StoresAndReadsBackEveryColumn) {
  Checkpointer store(":memory:");
  const std::int64_t root = store.Append(Row("t1", std::nullopt, "plan", 0));
  NewCheckpoint paused = Row("t1", root, "confirm", 1);
  paused.status = CheckpointStatus::kInterrupted;
  paused.interrupt = {{"tasks", {"pick red", "place on blue"}}};
  paused.world_snapshot = std::string("\0\x01\xffsnap", 7);
  const std::int64_t child = store.Append(paused);
  EXPECT_GT(child, root);

  const Checkpoint read = store.Get(child);
  EXPECT_EQ(read.info.checkpoint_id, child);
  EXPECT_EQ(read.info.parent_id, root);
  EXPECT_EQ(read.info.thread_id, "t1");
  EXPECT_EQ(read.info.node, "confirm");
  EXPECT_EQ(read.info.status, CheckpointStatus::kInterrupted);
  EXPECT_EQ(read.info.step_count, 1);
  EXPECT_FALSE(read.info.created_at.empty());
  EXPECT_EQ(read.state, paused.state);
  EXPECT_EQ(read.interrupt, paused.interrupt);
  EXPECT_EQ(read.world_snapshot, paused.world_snapshot);

  const Checkpoint first = store.Get(root);
  EXPECT_FALSE(first.info.parent_id.has_value());
  EXPECT_TRUE(first.interrupt.is_null());
  EXPECT_FALSE(first.world_snapshot.has_value());
  EXPECT_EQ(store.Latest("t1").info.checkpoint_id, child);
}

TEST(Checkpointer, HistoryThreadsAndLineageAcrossBranches) {
  Checkpointer store(":memory:");
  const std::int64_t a = store.Append(Row("t1", std::nullopt, "plan", 0));
  const std::int64_t other = store.Append(Row("t2", std::nullopt, "plan", 0));
  const std::int64_t b = store.Append(Row("t1", a, "confirm", 1));
  const std::int64_t c = store.Append(Row("t1", b, "execute", 2));
  const std::int64_t d = store.Append(Row("t1", a, "confirm", 1));  // a second branch from a

  const std::vector<CheckpointInfo> history = store.History("t1");
  ASSERT_EQ(history.size(), 4u);
  EXPECT_EQ(history[0].checkpoint_id, a);
  EXPECT_EQ(history[1].checkpoint_id, b);
  EXPECT_EQ(history[2].checkpoint_id, c);
  EXPECT_EQ(history[3].checkpoint_id, d);
  EXPECT_EQ(history[3].parent_id, a);
  EXPECT_EQ(store.Threads(), (std::vector<std::string>{"t1", "t2"}));
  EXPECT_EQ(store.Lineage(c), (std::vector<std::int64_t>{a, b, c}));
  EXPECT_EQ(store.Lineage(d), (std::vector<std::int64_t>{a, d}));
  EXPECT_EQ(store.Latest("t2").info.checkpoint_id, other);
  EXPECT_TRUE(store.HasThread("t2"));
  EXPECT_FALSE(store.HasThread("t3"));
}

TEST(Checkpointer, SurvivesReopening) {
  const auto path = FreshTempDir() / "checkpoints.sqlite";
  std::int64_t id = 0;
  {
    Checkpointer store(path);
    id = store.Append(Row("t1", std::nullopt, "plan", 0));
    store.Append(Row("t1", id, "confirm", 1));
  }
  Checkpointer reopened(path);
  EXPECT_EQ(reopened.History("t1").size(), 2u);
  EXPECT_EQ(reopened.Get(id).info.node, "plan");
}

TEST(Checkpointer, UnknownIdsAndThreadsAreClearInputErrors) {
  Checkpointer store(":memory:");
  const std::int64_t root = store.Append(Row("t1", std::nullopt, "plan", 0));
  KECRA_EXPECT_THROW_WITH(store.Get(42), InputError, "checkpoint 42 does not exist");
  KECRA_EXPECT_THROW_WITH(store.Lineage(42), InputError, "checkpoint 42 does not exist");
  KECRA_EXPECT_THROW_WITH(store.History("nope"), InputError, "thread 'nope' has no checkpoints");
  KECRA_EXPECT_THROW_WITH(store.Latest("nope"), InputError, "thread 'nope' has no checkpoints");
  KECRA_EXPECT_THROW_WITH(store.Append(Row("t1", 42, "plan", 1)), InputError, "parent checkpoint 42");
  KECRA_EXPECT_THROW_WITH(store.Append(Row("t2", root, "plan", 1)), InputError, "thread 't1'", "thread 't2'");
  KECRA_EXPECT_THROW_WITH(store.Append(Row("", std::nullopt, "plan", 0)), InputError, "thread id");
  EXPECT_EQ(store.History("t1").size(), 1u);  // nothing written by the failed appends
  EXPECT_EQ(store.Threads(), std::vector<std::string>{"t1"});
}

TEST(Checkpointer, ACorruptRowIsReportedNotFatalAndNotDeleted) {
  const auto path = FreshTempDir() / "checkpoints.sqlite";
  std::int64_t good = 0;
  std::int64_t bad = 0;
  std::int64_t odd = 0;
  {
    Checkpointer store(path);
    good = store.Append(Row("t1", std::nullopt, "plan", 0));
    bad = store.Append(Row("t1", good, "confirm", 1));
    odd = store.Append(Row("t1", bad, "execute", 2));
  }
  RawSql(path, "UPDATE graph_checkpoints SET state = '{not json' WHERE checkpoint_id = " + std::to_string(bad));
  RawSql(path, "UPDATE graph_checkpoints SET status = 'dancing' WHERE checkpoint_id = " + std::to_string(odd));
  Checkpointer store(path);
  KECRA_EXPECT_THROW_WITH(store.Get(bad), Error, ("checkpoint " + std::to_string(bad)), "corrupt",
                          "state", "{not json");
  KECRA_EXPECT_THROW_WITH(store.Get(odd), Error, "corrupt", "'dancing'");
  KECRA_EXPECT_THROW_WITH(store.History("t1"), Error, "'dancing'");
  EXPECT_EQ(store.Get(good).info.node, "plan");
  RawSql(path, "UPDATE graph_checkpoints SET status = 'ended' WHERE checkpoint_id = " + std::to_string(odd));
  EXPECT_EQ(store.History("t1").size(), 3u);  // the corrupt row is still there
}

TEST(Checkpointer, AnUnopenablePathIsAClearError) {
  KECRA_EXPECT_THROW_WITH(Checkpointer("/nonexistent-folder/x/checkpoints.sqlite"), Error,
                          "/nonexistent-folder/x/checkpoints.sqlite");
}

TEST(Checkpointer, AFileOfANewerSchemaIsRefusedAndKeepsItsRows) {
  const auto path = FreshTempDir() / "checkpoints.sqlite";
  {
    Checkpointer store(path);
    store.Append(Row("t1", std::nullopt, "plan", 0));
  }
  RawSql(path, "UPDATE graph_meta SET value = '3' WHERE name = 'schema_version'");
  KECRA_EXPECT_THROW_WITH(Checkpointer{path}, StorageError, ("checkpoint store " + path.string()),
                          "schema version 3", "newer");
  RawSql(path, "UPDATE graph_meta SET value = '2' WHERE name = 'schema_version'");
  EXPECT_EQ(Checkpointer(path).History("t1").size(), 1u);  // the refused open wrote nothing
}

TEST(Checkpointer, ThreadMetadataIsKeptReplacedAndCheckedAndVersion1FilesGainTheTable) {
  const auto path = FreshTempDir() / "checkpoints.sqlite";
  {
    Checkpointer store(path);
    store.Append(Row("t1", std::nullopt, "plan", 0));
    EXPECT_FALSE(store.ThreadMetadata("t1").has_value());
    store.SetThreadMetadata("t1", {{"scenario", "default"}, {"seed", 3}});
    store.SetThreadMetadata("t2", {{"scenario", "handover"}});  // before its first checkpoint
    store.SetThreadMetadata("t1", {{"scenario", "slip"}});      // replaced
    KECRA_EXPECT_THROW_WITH(store.SetThreadMetadata("t1", nlohmann::json::array({1})), InputError, "'t1'", "array");
    KECRA_EXPECT_THROW_WITH(store.SetThreadMetadata("", nlohmann::json::object()), InputError, "thread id");
  }
  Checkpointer reopened(path);
  KECRA_EXPECT_THROW_WITH(reopened.ForgetThreadMetadata("t1"), InputError, "'t1'", "1 checkpoints");
  reopened.SetThreadMetadata("t3", {{"scenario", "default"}});
  reopened.ForgetThreadMetadata("t3");  // a thread that never started
  EXPECT_FALSE(reopened.ThreadMetadata("t3").has_value());
  EXPECT_EQ(reopened.ThreadMetadata("t1")->dump(), R"({"scenario":"slip"})");
  EXPECT_EQ(reopened.ThreadMetadata("t2")->at("scenario"), "handover");
  RawSql(path, "UPDATE graph_threads SET metadata = '[1' WHERE thread_id = 't2'");
  KECRA_EXPECT_THROW_WITH(reopened.ThreadMetadata("t2"), Error, "'t2'", "corrupt", "[1");

  // A file of version 1 (no graph_threads) is migrated when opened and keeps its rows.
  const auto old_path = FreshTempDir() / "old.sqlite";
  {
    Checkpointer store(old_path);
    store.Append(Row("t1", std::nullopt, "plan", 0));
  }
  RawSql(old_path, "DROP TABLE graph_threads; UPDATE graph_meta SET value = '1' WHERE name = 'schema_version'");
  Checkpointer migrated(old_path);
  EXPECT_EQ(migrated.History("t1").size(), 1u);
  EXPECT_FALSE(migrated.ThreadMetadata("t1").has_value());
  migrated.SetThreadMetadata("t1", {{"mode", "kecra"}});
  EXPECT_EQ(migrated.ThreadMetadata("t1")->at("mode"), "kecra");
}

TEST(Checkpointer, StatusNamesRoundTrip) {
  for (CheckpointStatus status : {CheckpointStatus::kPending, CheckpointStatus::kInterrupted,
                                  CheckpointStatus::kEnded, CheckpointStatus::kStepCap}) {
    EXPECT_EQ(ParseCheckpointStatus(CheckpointStatusName(status)), status);
  }
  KECRA_EXPECT_THROW_WITH(ParseCheckpointStatus("paused"), InputError, "'paused'");
}

}  // namespace
}  // namespace kecra::graph
