#include "kecra/llm/response_cache.hpp"

#include <chrono>

#include "kecra/core/enum_names.hpp"
#include "kecra/core/error.hpp"
#include "kecra/core/sqlite.hpp"
#include "kecra/core/text.hpp"
#include "kecra/llm/llm_error.hpp"
#include "kecra/llm/request_json.hpp"

namespace kecra::llm {
namespace {

// The history of the schema; llm_cache_meta records the newest step a file has had.
const std::vector<sqlite::Migration> kMigrations = {
    {1,
     "CREATE TABLE IF NOT EXISTS llm_cache("
     "  key TEXT PRIMARY KEY,"
     "  endpoint TEXT NOT NULL,"
     "  model TEXT NOT NULL,"
     "  request TEXT NOT NULL,"
     "  response TEXT NOT NULL,"
     "  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')));"},
};

// Runs `work` and rethrows the StorageError of the SQLite helper as the CacheError this API
// promises (same message); every other exception passes through unchanged.
template <typename Work>
auto AsCacheError(Work&& work) -> decltype(work()) {
  try {
    return work();
  } catch (const CacheError&) {
    throw;
  } catch (const StorageError& error) {
    throw CacheError(error.what());
  }
}

// A short, one-line prefix of `text` for error messages.
std::string Preview(const std::string& text, std::size_t length = 60) {
  std::string preview = text.substr(0, length);
  for (char& c : preview) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  return ValidUtf8(text.size() > length ? preview + "..." : preview);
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
  return AsCacheError([&path] {
    auto db = std::make_unique<sqlite::Database>(path, "LLM cache");
    db->Exec("PRAGMA synchronous=NORMAL");
    db->Migrate("llm_cache_meta", kMigrations);
    return std::unique_ptr<ResponseCache>(new ResponseCache(path, std::move(db)));
  });
}

ResponseCache::ResponseCache(std::filesystem::path path, std::unique_ptr<sqlite::Database> db)
    : path_(std::move(path)), db_(std::move(db)) {}

ResponseCache::~ResponseCache() = default;

std::optional<std::string> ResponseCache::Lookup(const std::string& key) {
  std::lock_guard<std::mutex> lock(mutex_);
  return AsCacheError([&]() -> std::optional<std::string> {
    sqlite::Statement select(*db_, "SELECT response FROM llm_cache WHERE key = ?");
    select.Bind(1, key);
    if (select.Step()) {
      ++counters_.hits;
      return select.Text(0);
    }
    ++counters_.misses;
    return std::nullopt;
  });
}

void ResponseCache::Store(const CacheEntry& entry) {
  std::lock_guard<std::mutex> lock(mutex_);
  AsCacheError([&] {
    sqlite::Statement insert(*db_,
                             "INSERT OR IGNORE INTO llm_cache(key, endpoint, model, request, response, created_at) "
                             "VALUES(?, ?, ?, ?, ?, coalesce(?, strftime('%Y-%m-%dT%H:%M:%fZ','now')))");
    insert.Bind(1, entry.key).Bind(2, entry.endpoint).Bind(3, entry.model);
    insert.Bind(4, entry.request).Bind(5, entry.response);
    if (!entry.created_at.empty()) insert.Bind(6, entry.created_at);
    insert.Step();
  });
  ++counters_.writes;
}

CacheStats ResponseCache::Stats() {
  std::lock_guard<std::mutex> lock(mutex_);
  CacheStats stats = counters_;
  AsCacheError([&] {
    sqlite::Statement select(*db_,
                             "SELECT count(*), coalesce(sum(endpoint = 'chat/completions'), 0),"
                             " coalesce(sum(endpoint = 'embeddings'), 0),"
                             " coalesce(sum(length(CAST(request AS BLOB)) + length(CAST(response AS BLOB))), 0)"
                             " FROM llm_cache");
    if (select.Step()) {
      stats.entries = select.Int(0);
      stats.chat_entries = select.Int(1);
      stats.embedding_entries = select.Int(2);
      stats.stored_bytes = select.Int(3);
    }
  });
  return stats;
}

void ResponseCache::ForEach(const std::function<void(const CacheEntry&)>& visit) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Only the SQLite calls are translated: an exception from `visit` passes through unchanged.
  auto select = AsCacheError([this] {
    return std::make_unique<sqlite::Statement>(
        *db_, "SELECT key, endpoint, model, request, response, created_at FROM llm_cache ORDER BY rowid");
  });
  while (AsCacheError([&select] { return select->Step(); })) {
    const CacheEntry entry{select->Text(0), select->Text(1), select->Text(2),
                           select->Text(3), select->Text(4), select->Text(5)};
    visit(entry);
  }
}

CacheMergeSummary MergeCaches(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out) {
  if (inputs.empty()) throw InputError("cache merge: no input cache files");
  std::error_code ignored;
  for (const std::filesystem::path& input : inputs) {
    if (!std::filesystem::is_regular_file(input)) throw InputError("cache merge: no LLM cache file at " + input.string());
    if (std::filesystem::equivalent(input, out, ignored)) {
      throw InputError("cache merge: " + input.string() + " is both an input and the output");
    }
  }
  std::vector<std::unique_ptr<ResponseCache>> sources;
  for (const std::filesystem::path& input : inputs) sources.push_back(ResponseCache::Open(input));  // all readable before writing
  std::unique_ptr<ResponseCache> merged = ResponseCache::Open(out);
  CacheMergeSummary summary;
  for (const std::unique_ptr<ResponseCache>& source : sources) {
    source->ForEach([&](const CacheEntry& entry) {
      ++summary.read;
      const std::optional<std::string> present = merged->Lookup(entry.key);
      if (!present) {
        merged->Store(entry);
        ++summary.added;
      } else if (*present != entry.response) {
        ++summary.differing;
      }
    });
  }
  return summary;
}

std::int64_t ResponseCache::Clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  return AsCacheError([this] {
    sqlite::Statement remove(*db_, "DELETE FROM llm_cache");
    remove.Step();
    return db_->Changes();
  });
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
