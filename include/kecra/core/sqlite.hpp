// A thin RAII layer over SQLite shared by every store of kecra (checkpoints, the LLM cache, the
// knowledge graph): one connection, prepared statements that finalise themselves, transactions
// that roll back unless committed, and a schema version in a meta table with forward migrations.
// Every error is a StorageError whose message starts with the store's name and file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kecra/core/error.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace kecra::sqlite {

// How a file is opened.
enum class Access {
  kReadWrite,  // created when missing (its folder must exist)
  kReadOnly,   // must exist; every write fails
};

// One step of a schema's history: the SQL that takes version `to - 1` to version `to`.
struct Migration {
  int to = 0;
  const char* sql = "";
};

// An open SQLite file. Not copyable; one per store object (guard it with a mutex to share it).
class Database {
 public:
  // Opens `path` (":memory:" for a private in-memory database). `what` names the store in
  // messages ("checkpoint store"). Sets a 30 s busy timeout (Migrate sets the WAL journal, once
  // the file is known to be one this build reads). Throws StorageError naming the file and SQLite's message; a file that is not a
  // SQLite database is reported as such.
  Database(const std::filesystem::path& path, std::string what, Access access = Access::kReadWrite);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  // Runs one or more statements without results; throws StorageError with the SQL and the message.
  void Exec(const std::string& sql);
  // Brings the schema recorded in `meta_table` (name TEXT PRIMARY KEY, value TEXT) to the newest
  // version of `migrations` (ordered, `to` = 1, 2, ...), each step in its own transaction; a new
  // file gets every step. Throws StorageError, writing nothing, when the file records a newer
  // version than the newest step ("written by a newer kecra") or a version that is not a number.
  // A file opened read-write gets the WAL journal. Each step re-reads the version inside its
  // transaction, so two processes opening a new file at once run it once. Returns the version the file had before (0 for a new one). A read-only file must already be
  // at the newest version, or at `oldest_read_only` or newer when that is given (> 0): the
  // versions whose files this build's readers still read as they are.
  int Migrate(const std::string& meta_table, const std::vector<Migration>& migrations, int oldest_read_only = 0);
  // The value of `name` in `meta_table`, or nullopt (also when the table does not exist).
  std::optional<std::string> Meta(const std::string& meta_table, const std::string& name);
  // Sets `name` in `meta_table`.
  void SetMeta(const std::string& meta_table, const std::string& name, const std::string& value);

  // "checkpoint store /path/to/file.db", the prefix of every message.
  std::string Where() const;
  // Throws StorageError "<Where()>: <doing>: <SQLite's last message>".
  [[noreturn]] void Fail(const std::string& doing) const;
  // The rowid of the last INSERT on this connection.
  std::int64_t LastInsertId() const;
  // Rows changed by the last statement.
  std::int64_t Changes() const;
  bool read_only() const { return access_ == Access::kReadOnly; }
  const std::filesystem::path& path() const { return path_; }
  sqlite3* handle() const { return db_; }

 private:
  std::filesystem::path path_;
  std::string what_;
  Access access_;
  sqlite3* db_ = nullptr;
};

// A prepared statement; parameters count from 1, columns from 0.
class Statement {
 public:
  // Throws StorageError naming the SQL when it does not prepare.
  Statement(Database& db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& Bind(int index, const std::string& text);
  Statement& Bind(int index, std::int64_t value);
  Statement& Bind(int index, double value);
  Statement& BindNull(int index);
  Statement& BindBlob(int index, const void* bytes, std::size_t size);
  // Runs to the next row; true while a row is available. Throws StorageError on failure.
  bool Step();
  // Clears bindings and rewinds for another run.
  void Reset();

  bool IsNull(int column) const;
  std::string Text(int column) const;
  std::string Blob(int column) const;
  // The blob's bytes without a copy (valid until the next Step or Reset), and its size.
  const void* BlobData(int column) const;
  std::size_t Bytes(int column) const;
  std::int64_t Int(int column) const;
  double Double(int column) const;

 private:
  Database& db_;
  std::string sql_;
  sqlite3_stmt* statement_ = nullptr;
};

// BEGIN IMMEDIATE ... COMMIT; rolls back when left without Commit (an exception on the way).
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void Commit();

 private:
  Database& db_;
  bool committed_ = false;
};

}  // namespace kecra::sqlite
