#include "kecra/llm/response_cache.hpp"

#include <sqlite3.h>

#include <chrono>

#include "kecra/core/enum_names.hpp"
#include "kecra/core/error.hpp"
#include "kecra/llm/llm_error.hpp"
#include "kecra/llm/request_json.hpp"

namespace kecra::llm {
namespace {

constexpr int kTableVersion = 1;  // layout of the llm_cache tables
constexpr int kBusyTimeoutMs = 30000;

// A prepared statement that finalises itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::filesystem::path& path) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr) != SQLITE_OK) {
      throw CacheError("LLM cache " + path.string() + ": cannot prepare '" + sql +
                       "': " + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void Bind(int index, const std::string& text) {
    sqlite3_bind_text(statement_, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  }
  // sqlite3_step; true while a row is available.
  bool Step(const std::filesystem::path& path) {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw CacheError("LLM cache " + path.string() + ": " + sqlite3_errmsg(db_));
  }
  std::string Text(int column) const {
    const unsigned char* text = sqlite3_column_text(statement_, column);
    return text != nullptr ? std::string(reinterpret_cast<const char*>(text),
                                         static_cast<std::size_t>(sqlite3_column_bytes(statement_, column)))
                           : std::string();
  }
  std::int64_t Int(int column) const { return sqlite3_column_int64(statement_, column); }

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

void Execute(sqlite3* db, const char* sql, const std::filesystem::path& path) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    std::string text = message != nullptr ? message : sqlite3_errmsg(db);
    sqlite3_free(message);
    throw CacheError("LLM cache " + path.string() + ": '" + sql + "' failed: " + text);
  }
}

// A short, one-line prefix of `text` for error messages.
std::string Preview(const std::string& text, std::size_t length = 60) {
  std::string preview = text.substr(0, length);
  for (char& c : preview) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  return text.size() > length ? preview + "..." : preview;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void RequireCache(const ResponseCache* cache, CacheMode mode, const char* who) {
  if (cache == nullptr && mode != CacheMode::kOff) {
    throw InputError(std::string(who) + ": cache mode '" + CacheModeName(mode) +
                     "' needs a cache file");
  }
}

}  // namespace

namespace {

constexpr EnumName<CacheMode> kCacheModeNames[] = {
    {CacheMode::kOff, "off"}, {CacheMode::kReadWrite, "read-write"}, {CacheMode::kReplay, "replay"}};
static_assert(IsCompleteTable(kCacheModeNames));
// Other spellings people use for the same modes.
constexpr EnumName<CacheMode> kCacheModeAliases[] = {{CacheMode::kReadWrite, "rw"}, {CacheMode::kReplay, "replay-only"}};

}  // namespace

const char* CacheModeName(CacheMode mode) { return NameOf(kCacheModeNames, mode); }

CacheMode ParseCacheMode(std::string_view text) {
  if (const auto mode = ValueOf(kCacheModeNames, text)) return *mode;
  if (const auto mode = ValueOf(kCacheModeAliases, text)) return *mode;
  throw InputError("unknown cache mode '" + std::string(text) + "' (expected " + NameList(kCacheModeNames) + ")");
}

std::unique_ptr<ResponseCache> ResponseCache::Open(const std::filesystem::path& path) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(path.string().c_str(), &db,
                                 SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                                 nullptr);
  if (rc != SQLITE_OK) {
    std::string message = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close(db);
    throw CacheError("cannot open the LLM cache " + path.string() + ": " + message);
  }
  std::unique_ptr<ResponseCache> cache(new ResponseCache(path, db));
  sqlite3_busy_timeout(db, kBusyTimeoutMs);
  Execute(db, "PRAGMA journal_mode=WAL", path);
  Execute(db, "PRAGMA synchronous=NORMAL", path);
  Execute(db,
          "CREATE TABLE IF NOT EXISTS llm_cache_meta(name TEXT PRIMARY KEY, value TEXT NOT NULL);"
          "CREATE TABLE IF NOT EXISTS llm_cache("
          "  key TEXT PRIMARY KEY,"
          "  endpoint TEXT NOT NULL,"
          "  model TEXT NOT NULL,"
          "  request TEXT NOT NULL,"
          "  response TEXT NOT NULL,"
          "  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')));",
          path);
  {
    Statement insert(db, "INSERT OR IGNORE INTO llm_cache_meta(name, value) VALUES('schema_version', ?)",
                     path);
    insert.Bind(1, std::to_string(kTableVersion));
    insert.Step(path);
  }
  Statement select(db, "SELECT value FROM llm_cache_meta WHERE name = 'schema_version'", path);
  if (!select.Step(path) || select.Text(0) != std::to_string(kTableVersion)) {
    throw CacheError("LLM cache " + path.string() + " has schema version '" + select.Text(0) +
                     "', this build reads version " + std::to_string(kTableVersion) +
                     "; use another file");
  }
  return cache;
}

ResponseCache::ResponseCache(std::filesystem::path path, sqlite3* db)
    : path_(std::move(path)), db_(db) {}

ResponseCache::~ResponseCache() { sqlite3_close(db_); }

std::optional<std::string> ResponseCache::Lookup(const std::string& key) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement select(db_, "SELECT response FROM llm_cache WHERE key = ?", path_);
  select.Bind(1, key);
  if (select.Step(path_)) {
    ++counters_.hits;
    return select.Text(0);
  }
  ++counters_.misses;
  return std::nullopt;
}

void ResponseCache::Store(const CacheEntry& entry) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement insert(db_,
                   "INSERT OR IGNORE INTO llm_cache(key, endpoint, model, request, response) "
                   "VALUES(?, ?, ?, ?, ?)",
                   path_);
  insert.Bind(1, entry.key);
  insert.Bind(2, entry.endpoint);
  insert.Bind(3, entry.model);
  insert.Bind(4, entry.request);
  insert.Bind(5, entry.response);
  insert.Step(path_);
  ++counters_.writes;
}

CacheStats ResponseCache::Stats() {
  std::lock_guard<std::mutex> lock(mutex_);
  CacheStats stats = counters_;
  Statement select(db_,
                   "SELECT count(*), coalesce(sum(endpoint = 'chat/completions'), 0),"
                   " coalesce(sum(endpoint = 'embeddings'), 0),"
                   " coalesce(sum(length(CAST(request AS BLOB)) + length(CAST(response AS BLOB))), 0)"
                   " FROM llm_cache",
                   path_);
  if (select.Step(path_)) {
    stats.entries = select.Int(0);
    stats.chat_entries = select.Int(1);
    stats.embedding_entries = select.Int(2);
    stats.stored_bytes = select.Int(3);
  }
  return stats;
}

void ResponseCache::ForEach(const std::function<void(const CacheEntry&)>& visit) {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement select(db_,
                   "SELECT key, endpoint, model, request, response, created_at FROM llm_cache "
                   "ORDER BY rowid",
                   path_);
  while (select.Step(path_)) {
    CacheEntry entry{select.Text(0), select.Text(1), select.Text(2),
                     select.Text(3), select.Text(4), select.Text(5)};
    visit(entry);
  }
}

std::int64_t ResponseCache::Clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  Statement remove(db_, "DELETE FROM llm_cache", path_);
  remove.Step(path_);
  return sqlite3_changes64(db_);
}

CachingChatModel::CachingChatModel(std::unique_ptr<ChatModel> backend, ResponseCache* cache,
                                   CacheMode mode)
    : backend_(std::move(backend)), cache_(cache), mode_(mode) {
  RequireCache(cache_, mode_, "caching chat model");
  if (backend_ == nullptr && mode_ != CacheMode::kReplay) {
    throw InputError(std::string("caching chat model: cache mode '") + CacheModeName(mode_) +
                     "' needs a backend");
  }
}

std::string CachingChatModel::Describe() const {
  const std::string inner = backend_ ? backend_->Describe() : std::string("none");
  if (mode_ == CacheMode::kOff) return inner;
  return "cached(" + std::string(CacheModeName(mode_)) + ", " + cache_->path().string() + ", " +
         inner + ")";
}

ChatResponse CachingChatModel::Complete(const ChatRequest& request) {
  if (mode_ == CacheMode::kOff) return backend_->Complete(request);
  request.Validate();
  const auto start = std::chrono::steady_clock::now();
  const nlohmann::json canonical = CanonicalChatRequest(request);
  const std::string key = CacheKey(canonical);
  if (std::optional<std::string> stored = cache_->Lookup(key)) {
    const nlohmann::json json = nlohmann::json::parse(*stored, nullptr, false);
    ChatResponse response = ChatResponseFromJson(json);
    response.from_cache = true;
    response.attempts = 0;
    response.latency_s = SecondsSince(start);
    return response;
  }
  if (mode_ == CacheMode::kReplay) {
    const std::string last = request.messages.empty() ? "" : request.messages.back().content;
    throw LlmError(LlmErrorKind::kReplayMiss,
                   "replay mode: no recorded answer in " + cache_->path().string() +
                       " for the chat request to model '" + request.model +
                       "' whose last message starts '" + Preview(last) + "' (key " + key + ")");
  }
  ChatResponse response = backend_->Complete(request);  // an error propagates and is not stored
  cache_->Store({key, kChatEndpoint, request.model, canonical.dump(),
                 ChatResponseToJson(response).dump(), ""});
  return response;
}

CachingEmbedder::CachingEmbedder(std::unique_ptr<Embedder> backend, ResponseCache* cache,
                                 CacheMode mode)
    : backend_(std::move(backend)), cache_(cache), mode_(mode) {
  RequireCache(cache_, mode_, "caching embedder");
  if (backend_ == nullptr) throw InputError("caching embedder: no backend embedder given");
}

std::string CachingEmbedder::ModelId() const { return backend_->ModelId(); }

int CachingEmbedder::Dimension() const { return backend_->Dimension(); }

Embeddings CachingEmbedder::Embed(const std::vector<std::string>& texts) {
  if (mode_ == CacheMode::kOff) return backend_->Embed(texts);
  const auto start = std::chrono::steady_clock::now();
  const std::string model = backend_->ModelId();
  const nlohmann::json canonical = CanonicalEmbeddingRequest(model, texts);
  const std::string key = CacheKey(canonical);
  if (std::optional<std::string> stored = cache_->Lookup(key)) {
    Embeddings embeddings = EmbeddingsFromJson(nlohmann::json::parse(*stored, nullptr, false));
    embeddings.from_cache = true;
    embeddings.latency_s = SecondsSince(start);
    return embeddings;
  }
  if (mode_ == CacheMode::kReplay) {
    const std::string first = texts.empty() ? "" : texts.front();
    throw LlmError(LlmErrorKind::kReplayMiss,
                   "replay mode: no recorded embeddings in " + cache_->path().string() +
                       " for model '" + model + "' and " + std::to_string(texts.size()) +
                       " text(s) starting '" + Preview(first) + "' (key " + key + ")");
  }
  Embeddings embeddings = backend_->Embed(texts);
  cache_->Store({key, kEmbeddingsEndpoint, model, canonical.dump(),
                 EmbeddingsToJson(embeddings).dump(), ""});
  return embeddings;
}

}  // namespace kecra::llm
