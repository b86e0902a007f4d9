// The record/replay cache: answers of model calls in SQLite, keyed by the SHA-256 of the
// canonical request, so that a recorded run can be re-scored bit for bit without a server.
//
// Schema (one file, WAL journal, synchronous=NORMAL):
//   llm_cache(key TEXT PRIMARY KEY, endpoint TEXT, model TEXT, request TEXT, response TEXT,
//             created_at TEXT)   -- request: canonical JSON; response: stored answer JSON
//   llm_cache_meta(name TEXT PRIMARY KEY, value TEXT)  -- "schema_version" = 1
// Neither table holds the API key: requests are stored in canonical form, which has none.
// The schema is applied through kecra::sqlite::Database::Migrate (version 1 is the layout above).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kecra/llm/chat_model.hpp"
#include "kecra/llm/embedder.hpp"

namespace kecra::sqlite {
class Database;
}  // namespace kecra::sqlite

namespace kecra::llm {

// How a caching decorator uses the cache.
enum class CacheMode {
  kOff,        // always call the backend; the cache is neither read nor written
  kReadWrite,  // answer from the cache when possible, record every successful backend answer
  kReplay,     // answer only from the cache; a miss is LlmError(kReplayMiss), no backend call
};

// "off", "read-write" or "replay".
const char* CacheModeName(CacheMode mode);
// Parses "off", "read-write" (or "rw") and "replay" (or "replay-only"); throws InputError naming the text otherwise.
CacheMode ParseCacheMode(std::string_view text);

// One stored answer.
struct CacheEntry {
  std::string key;
  std::string endpoint;  // "chat/completions" or "embeddings"
  std::string model;
  std::string request;   // canonical request JSON
  std::string response;  // stored answer JSON
  std::string created_at;  // UTC, ISO 8601
};

// Size of the cache file's contents, and this process's use of it.
struct CacheStats {
  std::int64_t entries = 0;
  std::int64_t chat_entries = 0;
  std::int64_t embedding_entries = 0;
  std::int64_t stored_bytes = 0;  // request + response text, bytes
  std::int64_t hits = 0;          // lookups answered by this object since it was opened
  std::int64_t misses = 0;        // lookups that found nothing
  std::int64_t writes = 0;        // answers stored by this object
};

// A SQLite cache file. Safe to use from several threads at once (one connection behind a
// mutex) and from several processes (WAL journal, busy timeout). Every SQLite failure is a
// CacheError whose message names the LLM cache file and SQLite's reason.
class ResponseCache {
 public:
  // Opens or creates the cache at `path` (its folder must exist). Throws CacheError naming the
  // file and SQLite's message, also when the file is not a SQLite database or was written by a
  // newer schema version.
  static std::unique_ptr<ResponseCache> Open(const std::filesystem::path& path);

  ~ResponseCache();
  ResponseCache(const ResponseCache&) = delete;
  ResponseCache& operator=(const ResponseCache&) = delete;

  // The stored answer JSON for `key`, or nothing.
  std::optional<std::string> Lookup(const std::string& key);
  // Stores an answer (created now, or at `entry.created_at` when given); a key that is already
  // present keeps its first answer.
  void Store(const CacheEntry& entry);
  // Counts of the stored entries plus this object's hits, misses and writes.
  CacheStats Stats();
  // Calls `visit` for every entry, oldest first.
  void ForEach(const std::function<void(const CacheEntry&)>& visit);
  // Deletes every entry; returns how many there were.
  std::int64_t Clear();

  // The file this cache was opened on.
  const std::filesystem::path& path() const { return path_; }

 private:
  ResponseCache(std::filesystem::path path, std::unique_ptr<sqlite::Database> db);

  std::filesystem::path path_;
  std::unique_ptr<sqlite::Database> db_;
  std::mutex mutex_;  // guards db_ and counters_
  CacheStats counters_;
};

// What MergeCaches did.
struct CacheMergeSummary {
  std::int64_t read = 0;       // entries in the inputs
  std::int64_t added = 0;      // entries the output did not hold before
  std::int64_t differing = 0;  // keys already present with another answer (the first kept)
};

// Adds every entry of the `inputs` (per-shard caches of a cluster run, say) to the cache at `out`,
// created if needed; a key already there keeps its answer and creation time. Throws InputError
// for a missing input or an input that is the output, CacheError for a file that is no cache.
CacheMergeSummary MergeCaches(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out);

// A ChatModel that answers from a ResponseCache and records the backend's successful answers.
// Errors are never recorded.
class CachingChatModel final : public ChatModel {
 public:
  // `backend` may be null only in kReplay mode. `cache` must outlive this object; it may be null
  // only in kOff mode.
  CachingChatModel(std::unique_ptr<ChatModel> backend, ResponseCache* cache, CacheMode mode);

  ChatResponse Complete(const ChatRequest& request) override;
  std::string Describe() const override;

 private:
  std::unique_ptr<ChatModel> backend_;
  ResponseCache* cache_;
  CacheMode mode_;
};

// An Embedder that answers from a ResponseCache and records the backend's answers. The whole
// batch is one entry.
class CachingEmbedder final : public Embedder {
 public:
  // `backend` is required (its ModelId is part of the key; in kReplay mode it is never called).
  // `cache` must outlive this object; it may be null only in kOff mode.
  CachingEmbedder(std::unique_ptr<Embedder> backend, ResponseCache* cache, CacheMode mode);

  Embeddings Embed(const std::vector<std::string>& texts) override;
  std::string ModelId() const override;
  int Dimension() const override;

 private:
  std::unique_ptr<Embedder> backend_;
  ResponseCache* cache_;
  CacheMode mode_;
};

}  // namespace kecra::llm
