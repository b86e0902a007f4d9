// The shared SQLite layer: opening, migrations forward and refused, read-only files, transactions.
#include "kecra/core/sqlite.hpp"

#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "kecra/core/error.hpp"

namespace kecra::sqlite {
namespace {

// A fresh, empty folder under the system's temporary folder for one test.
std::filesystem::path FreshTempDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("kecra_core_" + std::string(info->test_suite_name()) + "_" + info->name() +
                                     "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The whole file, byte for byte.
std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The message of the StorageError that `work` throws; fails the test when it throws nothing.
template <typename Work>
std::string StorageErrorOf(Work&& work) {
  try {
    work();
  } catch (const StorageError& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected a StorageError";
  return "";
}

// The value of a one-row, one-column query.
std::int64_t Count(Database& db, const std::string& sql) {
  Statement select(db, sql);
  EXPECT_TRUE(select.Step()) << sql;
  return select.Int(0);
}

// Two steps: a table, then a new column with a default and a second table.
const std::vector<Migration> kTwoSteps = {
    {1, "CREATE TABLE items(id INTEGER PRIMARY KEY, name TEXT NOT NULL)"},
    {2, "ALTER TABLE items ADD COLUMN colour TEXT NOT NULL DEFAULT 'grey';"
        "CREATE TABLE tags(item INTEGER NOT NULL, tag TEXT NOT NULL)"},
};
const std::vector<Migration> kFirstStep(kTwoSteps.begin(), kTwoSteps.begin() + 1);

TEST(SqliteTest, ANewFileGetsEveryMigrationAndRecordsTheNewestVersion) {
  const auto path = FreshTempDir() / "store.sqlite";
  {
    Database db(path, "test store");
    EXPECT_EQ(db.Migrate("test_meta", kTwoSteps), 0);  // it had no version before
    EXPECT_EQ(db.Meta("test_meta", "schema_version"), "2");
    db.Exec("INSERT INTO items(name) VALUES('cube')");
    db.Exec("INSERT INTO tags(item, tag) VALUES(1, 'red')");
    Statement select(db, "SELECT name, colour FROM items");
    ASSERT_TRUE(select.Step());
    EXPECT_EQ(select.Text(0), "cube");
    EXPECT_EQ(select.Text(1), "grey");  // the column of step 2
    EXPECT_FALSE(select.Step());
  }
  Database reopened(path, "test store");
  EXPECT_EQ(reopened.Migrate("test_meta", kTwoSteps), 2);  // nothing left to do
  EXPECT_EQ(Count(reopened, "SELECT count(*) FROM tags"), 1);
  EXPECT_EQ(reopened.Where(), "test store " + path.string());
}

TEST(SqliteTest, AnOlderFileIsMigratedForwardAndKeepsItsRows) {
  const auto path = FreshTempDir() / "store.sqlite";
  {
    Database db(path, "test store");
    EXPECT_EQ(db.Migrate("test_meta", kFirstStep), 0);
    EXPECT_EQ(db.Meta("test_meta", "schema_version"), "1");
    db.Exec("INSERT INTO items(name) VALUES('cube'), ('sphere')");
    EXPECT_EQ(db.Changes(), 2);
    EXPECT_EQ(db.LastInsertId(), 2);
  }
  Database db(path, "test store");
  EXPECT_EQ(db.Migrate("test_meta", kTwoSteps), 1);
  EXPECT_EQ(db.Meta("test_meta", "schema_version"), "2");
  Statement select(db, "SELECT id, name, colour FROM items ORDER BY id");
  ASSERT_TRUE(select.Step());
  EXPECT_EQ(select.Int(0), 1);
  EXPECT_EQ(select.Text(1), "cube");
  EXPECT_EQ(select.Text(2), "grey");
  ASSERT_TRUE(select.Step());
  EXPECT_EQ(select.Text(1), "sphere");
  EXPECT_FALSE(select.Step());
  EXPECT_EQ(Count(db, "SELECT count(*) FROM tags"), 0);  // step 2 ran: the table exists
}

TEST(SqliteTest, AFileOfANewerVersionIsRefusedAndNothingIsWritten) {
  const auto path = FreshTempDir() / "store.sqlite";
  {
    Database db(path, "test store");
    db.Migrate("test_meta", kTwoSteps);
    db.Exec("INSERT INTO items(name) VALUES('cube')");
  }
  const std::string before = ReadBytes(path);
  ASSERT_FALSE(before.empty());
  std::string message;
  {
    Database db(path, "test store");
    message = StorageErrorOf([&db] { db.Migrate("test_meta", kFirstStep); });
    EXPECT_EQ(db.Meta("test_meta", "schema_version"), "2");  // not lowered
  }
  EXPECT_NE(message.find("newer"), std::string::npos) << message;
  EXPECT_NE(message.find("version 2"), std::string::npos) << message;
  EXPECT_NE(message.find("up to 1"), std::string::npos) << message;
  EXPECT_NE(message.find("test store " + path.string()), std::string::npos) << message;
  EXPECT_EQ(ReadBytes(path), before);  // byte for byte
  EXPECT_FALSE(std::filesystem::exists(path.string() + "-wal"));
}

TEST(SqliteTest, AVersionThatIsNotANumberIsRefused) {
  const auto path = FreshTempDir() / "store.sqlite";
  Database db(path, "test store");
  db.Migrate("test_meta", kFirstStep);
  db.SetMeta("test_meta", "schema_version", "one");
  const std::string message = StorageErrorOf([&db] { db.Migrate("test_meta", kTwoSteps); });
  EXPECT_NE(message.find("'one'"), std::string::npos) << message;
  EXPECT_NE(message.find("not a number"), std::string::npos) << message;
  EXPECT_EQ(Count(db, "SELECT count(*) FROM sqlite_master WHERE name = 'tags'"), 0);  // step 2 did not run
}

TEST(SqliteTest, AFileThatIsNotSqliteIsReportedAsSuch) {
  const auto path = FreshTempDir() / "notes.sqlite";
  {
    std::ofstream out(path, std::ios::binary);
    out << "these are my notes, not a database; long enough to fill a header of one hundred bytes, "
           "which SQLite reads first to decide whether the file is one of its own.\n";
  }
  const std::string before = ReadBytes(path);
  const std::string message = StorageErrorOf([&path] { Database db(path, "test store"); });
  EXPECT_NE(message.find("is not a SQLite database"), std::string::npos) << message;
  EXPECT_NE(message.find("test store " + path.string()), std::string::npos) << message;
  EXPECT_EQ(ReadBytes(path), before);
}

TEST(SqliteTest, ReadOnlyNeedsAnExistingFileAndRefusesWrites) {
  const auto dir = FreshTempDir();
  const auto missing = dir / "missing.sqlite";
  const std::string message = StorageErrorOf([&missing] { Database db(missing, "test store", Access::kReadOnly); });
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  EXPECT_NE(message.find(missing.string()), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(missing));  // not created

  const auto path = dir / "store.sqlite";
  {
    Database db(path, "test store");
    db.Migrate("test_meta", kFirstStep);
    db.Exec("INSERT INTO items(name) VALUES('cube')");
  }
  Database reader(path, "test store", Access::kReadOnly);
  EXPECT_TRUE(reader.read_only());
  EXPECT_EQ(reader.Migrate("test_meta", kFirstStep), 1);  // already at the newest: allowed
  const std::string migrate = StorageErrorOf([&reader] { reader.Migrate("test_meta", kTwoSteps); });
  EXPECT_NE(migrate.find("read-only"), std::string::npos) << migrate;
  const std::string write = StorageErrorOf([&reader] { reader.Exec("INSERT INTO items(name) VALUES('sphere')"); });
  EXPECT_NE(write.find("readonly"), std::string::npos) << write;  // SQLite's "attempt to write a readonly database"
  EXPECT_EQ(Count(reader, "SELECT count(*) FROM items"), 1);
  EXPECT_EQ(reader.Meta("test_meta", "schema_version"), "1");
}

TEST(SqliteTest, ATransactionRollsBackUnlessCommitted) {
  Database db(":memory:", "test store");
  db.Migrate("test_meta", kFirstStep);
  {
    Transaction transaction(db);
    db.Exec("INSERT INTO items(name) VALUES('dropped')");
    EXPECT_EQ(Count(db, "SELECT count(*) FROM items"), 1);  // visible inside
  }
  EXPECT_EQ(Count(db, "SELECT count(*) FROM items"), 0);
  try {
    Transaction transaction(db);
    db.Exec("INSERT INTO items(name) VALUES('dropped too')");
    db.Exec("INSERT INTO no_such_table VALUES(1)");
    transaction.Commit();
    ADD_FAILURE() << "the insert into a missing table must throw";
  } catch (const StorageError& error) {
    EXPECT_NE(std::string(error.what()).find("no_such_table"), std::string::npos) << error.what();
  }
  EXPECT_EQ(Count(db, "SELECT count(*) FROM items"), 0);
  {
    Transaction transaction(db);
    Statement insert(db, "INSERT INTO items(name) VALUES(?)");
    insert.Bind(1, std::string("kept")).Step();
    transaction.Commit();
  }
  Statement select(db, "SELECT name FROM items");
  ASSERT_TRUE(select.Step());
  EXPECT_EQ(select.Text(0), "kept");
  EXPECT_FALSE(select.Step());
}

}  // namespace
}  // namespace kecra::sqlite
