// The models a trial or a session talks to, as the options name them: the chat model (the offline
// reference planner or an OpenAI-compatible server) and the embedder long-term memory uses (the
// offline n-gram embedder, or the server's embeddings), both optionally through the record/replay
// cache.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "kecra/llm/chat_model.hpp"
#include "kecra/llm/embedder.hpp"
#include "kecra/llm/response_cache.hpp"

namespace kecra::harness {

struct LlmSettings {
  std::string backend = "reference";  // "reference" (offline planner) or "openai" (any OpenAI-compatible server)
  std::string model;                  // the model name for openai (default gpt-4o)
  std::string embedding_model;        // the embedding model for openai (default text-embedding-3-small)
  std::string base_url;               // overrides OPENAI_BASE_URL (empty: the environment's, else OpenAI's)
  std::filesystem::path cache_path;   // record/replay cache file (empty: no cache)
  llm::CacheMode cache_mode = llm::CacheMode::kReadWrite;
  std::uint64_t seed = 1;             // the reference planner's seed; sent to servers as `seed`
  double timeout_s = 120.0;           // openai: the limit on one HTTP attempt, s (retries follow llm::RetryPolicy)
};

// The model name requests under `settings` send: the reference planner's, or the server model
// (default gpt-4o).
std::string ModelNameOf(const LlmSettings& settings);

// Owns the model chain (backend, cache, caching decorator) for as long as it is used.
class ChatBackend {
 public:
  // Builds what `settings` name. Replay never builds a backend (no server or key is needed) and
  // needs a cache file. Throws InputError for an unknown backend, replay without a cache file or
  // a missing key for OpenAI's own API; llm::CacheError for a cache file that cannot be used.
  static std::unique_ptr<ChatBackend> Open(const LlmSettings& settings);
  // Any other chat model (a test double, a custom backend), sending `model_name` and `seed`; the
  // embedder is the offline one.
  static std::unique_ptr<ChatBackend> Wrap(std::unique_ptr<llm::ChatModel> model, std::string model_name, std::uint64_t seed);

  // The model to call.
  llm::ChatModel& model() { return *chat_; }
  // The embedder of long-term memory (reference: offline n-grams; openai: the server's embeddings).
  llm::Embedder& embedder() { return *embedder_; }
  // The model name sent in requests ("reference-planner-v1", "gpt-4o", ...).
  const std::string& model_name() const { return model_name_; }
  // The seed sent with every request (the reference planner's seed).
  std::uint64_t seed() const { return seed_; }
  // The whole chain for people, e.g. "cached(read-write, cache.db, reference planner (...))".
  std::string Describe() const { return chat_->Describe(); }
  // The model that answers, without the cache in front of it (where answers are kept is not what
  // they are): "reference planner (...)", "openai(http://...)", or for replay only
  // "replayed answers of MODEL_NAME". What trial records name.
  const std::string& model_description() const { return model_description_; }

 private:
  ChatBackend() = default;
  std::unique_ptr<llm::ResponseCache> cache_;
  std::unique_ptr<llm::ChatModel> chat_;
  std::unique_ptr<llm::Embedder> embedder_;
  std::string model_name_;
  std::string model_description_;
  std::uint64_t seed_ = 1;
};

}  // namespace kecra::harness
