#include "kecra/harness/chat_backend.hpp"

#include <algorithm>
#include <chrono>

#include "kecra/core/error.hpp"
#include "kecra/llm/offline_embedder.hpp"
#include "kecra/llm/openai_client.hpp"
#include "kecra/planner/reference_planner.hpp"

namespace kecra::harness {
namespace {

constexpr const char* kDefaultOpenAiModel = "gpt-4o";

llm::OpenAiConfig ServerConfig(const LlmSettings& s) {
  llm::OpenAiConfig config = llm::OpenAiConfig::FromEnvironment();
  if (!s.base_url.empty()) config.base_url = s.base_url;
  if (!s.embedding_model.empty()) config.embedding_model = s.embedding_model;
  config.total_timeout = std::chrono::milliseconds(static_cast<std::int64_t>(s.timeout_s * 1000.0));
  config.connect_timeout = std::min(config.connect_timeout, config.total_timeout);
  return config;
}

std::unique_ptr<llm::ChatModel> MakeBackend(const LlmSettings& s) {
  if (s.backend == "reference") return planner::MakeReferencePlanner(s.seed);
  const llm::OpenAiConfig config = ServerConfig(s);
  config.RequireKey();
  return std::make_unique<llm::OpenAiChatModel>(config);
}

// The embedder that goes with the backend; a server's is built even in replay (its model id keys
// the cache) but is then never called.
std::unique_ptr<llm::Embedder> MakeEmbedder(const LlmSettings& s) {
  if (s.backend == "reference") return std::make_unique<llm::OfflineEmbedder>();
  return std::make_unique<llm::OpenAiEmbedder>(ServerConfig(s));
}

}  // namespace

std::string ModelNameOf(const LlmSettings& s) {
  return s.backend == "openai" ? (s.model.empty() ? kDefaultOpenAiModel : s.model) : planner::kReferencePlannerModel;
}

std::unique_ptr<ChatBackend> ChatBackend::Open(const LlmSettings& s) {
  if (s.backend != "reference" && s.backend != "openai") {
    throw InputError("unknown --llm '" + s.backend + "'; use reference or openai");
  }
  const bool replay = s.cache_mode == llm::CacheMode::kReplay;
  if (replay && s.cache_path.empty()) throw InputError("--cache-mode replay needs --cache FILE");
  std::unique_ptr<ChatBackend> out(new ChatBackend());
  out->seed_ = s.seed;
  out->model_name_ = ModelNameOf(s);
  std::unique_ptr<llm::ChatModel> backend = replay ? nullptr : MakeBackend(s);
  out->model_description_ = backend ? backend->Describe() : "replayed answers of " + out->model_name_;
  std::unique_ptr<llm::Embedder> embedder = MakeEmbedder(s);
  if (s.cache_path.empty() || s.backend == "reference") {
    // The offline embedder is cheap and deterministic: it is never cached.
    out->embedder_ = std::move(embedder);
  }
  if (s.cache_path.empty()) {
    out->chat_ = std::move(backend);
  } else {
    out->cache_ = llm::ResponseCache::Open(s.cache_path);
    out->chat_ = std::make_unique<llm::CachingChatModel>(std::move(backend), out->cache_.get(), s.cache_mode);
    if (!out->embedder_) out->embedder_ = std::make_unique<llm::CachingEmbedder>(std::move(embedder), out->cache_.get(), s.cache_mode);
  }
  return out;
}

std::unique_ptr<ChatBackend> ChatBackend::Wrap(std::unique_ptr<llm::ChatModel> model, std::string model_name,
                                               std::uint64_t seed) {
  if (!model) throw InputError("ChatBackend::Wrap: no chat model");
  std::unique_ptr<ChatBackend> out(new ChatBackend());
  out->chat_ = std::move(model);
  out->model_description_ = out->chat_->Describe();
  out->embedder_ = std::make_unique<llm::OfflineEmbedder>();
  out->model_name_ = std::move(model_name);
  out->seed_ = seed;
  return out;
}

}  // namespace kecra::harness
