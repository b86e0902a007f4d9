#include "kecra/core/sqlite.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cctype>

namespace kecra::sqlite {
namespace {

constexpr int kBusyTimeoutMs = 30000;

bool IsNumber(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

}  // namespace

Database::Database(const std::filesystem::path& path, std::string what, Access access)
    : path_(path), what_(std::move(what)), access_(access) {
  const bool memory = path.string() == ":memory:";
  if (access == Access::kReadOnly && !memory && !std::filesystem::exists(path)) {
    throw StorageError(Where() + " does not exist (it is opened read-only, so it is not created)");
  }
  const int flags = (access == Access::kReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) |
                    SQLITE_OPEN_FULLMUTEX;
  const int rc = sqlite3_open_v2(path.string().c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw StorageError("cannot open the " + Where() + ": " + message);
  }
  sqlite3_busy_timeout(db_, kBusyTimeoutMs);
  try {
    // SQLite reads the header lazily: a file that is not a database fails here, on first use.
    if (sqlite3_exec(db_, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr) != SQLITE_OK) {
      const int code = sqlite3_errcode(db_);
      if (code == SQLITE_NOTADB) throw StorageError(Where() + " is not a SQLite database (" + sqlite3_errmsg(db_) + ")");
      Fail("cannot read the file");
    }
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

Database::~Database() { sqlite3_close(db_); }

std::string Database::Where() const { return what_ + " " + path_.string(); }

void Database::Fail(const std::string& doing) const {
  throw StorageError(Where() + ": " + doing + ": " + (db_ != nullptr ? sqlite3_errmsg(db_) : "not open"));
}

void Database::Exec(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message != nullptr ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    const std::string shown = sql.size() > 80 ? sql.substr(0, 80) + "..." : sql;
    throw StorageError(Where() + ": '" + shown + "' failed: " + text);
  }
}

std::int64_t Database::LastInsertId() const { return sqlite3_last_insert_rowid(db_); }

std::int64_t Database::Changes() const { return sqlite3_changes64(db_); }

std::optional<std::string> Database::Meta(const std::string& meta_table, const std::string& name) {
  Statement exists(*this, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
  exists.Bind(1, meta_table);
  if (!exists.Step()) return std::nullopt;
  Statement select(*this, "SELECT value FROM " + meta_table + " WHERE name = ?");
  select.Bind(1, name);
  if (!select.Step()) return std::nullopt;
  return select.Text(0);
}

void Database::SetMeta(const std::string& meta_table, const std::string& name, const std::string& value) {
  Statement upsert(*this, "INSERT INTO " + meta_table + "(name, value) VALUES(?, ?) "
                                                        "ON CONFLICT(name) DO UPDATE SET value = excluded.value");
  upsert.Bind(1, name).Bind(2, value);
  upsert.Step();
}

int Database::Migrate(const std::string& meta_table, const std::vector<Migration>& migrations, int oldest_read_only) {
  const int newest = migrations.empty() ? 0 : migrations.back().to;
  // The version as recorded; nothing is written before it is known to be one this build reads.
  const auto recorded_version = [&]() -> int {
    const std::optional<std::string> recorded = Meta(meta_table, "schema_version");
    if (recorded && !IsNumber(*recorded)) {
      throw StorageError(Where() + " records schema version '" + *recorded + "', which is not a number; use another file");
    }
    const int version = recorded ? std::stoi(*recorded) : 0;
    if (version > newest) {
      throw StorageError(Where() + " has schema version " + std::to_string(version) + ", written by a newer kecra; this build reads "
                         "versions up to " + std::to_string(newest) + " (nothing was written)");
    }
    return version;
  };
  const int before = recorded_version();
  if (access_ == Access::kReadOnly && oldest_read_only > 0 && before >= oldest_read_only) return before;
  if (before < newest && access_ == Access::kReadOnly) {
    throw StorageError(Where() + " has schema version " + std::to_string(before) + " and is opened read-only; open it once "
                       "read-write to migrate it to version " + std::to_string(newest));
  }
  if (access_ == Access::kReadWrite && path_.string() != ":memory:") Exec("PRAGMA journal_mode=WAL");
  for (const Migration& step : migrations) {
    if (step.to <= before) continue;
    Transaction transaction(*this);
    if (recorded_version() >= step.to) continue;  // another process migrated it meanwhile
    Exec("CREATE TABLE IF NOT EXISTS " + meta_table + "(name TEXT PRIMARY KEY, value TEXT NOT NULL)");
    Exec(step.sql);
    SetMeta(meta_table, "schema_version", std::to_string(step.to));
    transaction.Commit();
  }
  return before;
}

Statement::Statement(Database& db, const std::string& sql) : db_(db), sql_(sql) {
  if (sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
    db.Fail("cannot prepare '" + sql + "'");
  }
}

Statement::~Statement() { sqlite3_finalize(statement_); }

Statement& Statement::Bind(int index, const std::string& text) {
  sqlite3_bind_text(statement_, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  return *this;
}

Statement& Statement::Bind(int index, std::int64_t value) {
  sqlite3_bind_int64(statement_, index, value);
  return *this;
}

Statement& Statement::Bind(int index, double value) {
  sqlite3_bind_double(statement_, index, value);
  return *this;
}

Statement& Statement::BindNull(int index) {
  sqlite3_bind_null(statement_, index);
  return *this;
}

Statement& Statement::BindBlob(int index, const void* bytes, std::size_t size) {
  sqlite3_bind_blob64(statement_, index, bytes, size, SQLITE_TRANSIENT);
  return *this;
}

bool Statement::Step() {
  const int rc = sqlite3_step(statement_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  const std::string shown = sql_.size() > 80 ? sql_.substr(0, 80) + "..." : sql_;
  db_.Fail("'" + shown + "' failed");
}

void Statement::Reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

bool Statement::IsNull(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }

std::string Statement::Text(int column) const {
  const unsigned char* text = sqlite3_column_text(statement_, column);
  return text != nullptr ? std::string(reinterpret_cast<const char*>(text), Bytes(column)) : std::string();
}

std::string Statement::Blob(int column) const {
  const void* bytes = sqlite3_column_blob(statement_, column);
  return bytes != nullptr ? std::string(static_cast<const char*>(bytes), Bytes(column)) : std::string();
}

const void* Statement::BlobData(int column) const { return sqlite3_column_blob(statement_, column); }

std::size_t Statement::Bytes(int column) const { return static_cast<std::size_t>(sqlite3_column_bytes(statement_, column)); }

std::int64_t Statement::Int(int column) const { return sqlite3_column_int64(statement_, column); }

double Statement::Double(int column) const { return sqlite3_column_double(statement_, column); }

Transaction::Transaction(Database& db) : db_(db) { db_.Exec("BEGIN IMMEDIATE"); }

Transaction::~Transaction() {
  if (!committed_) sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::Commit() {
  db_.Exec("COMMIT");
  committed_ = true;
}

}  // namespace kecra::sqlite
