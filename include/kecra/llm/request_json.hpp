// The JSON forms of requests and answers: what is sent to an OpenAI-compatible server, the
// canonical form the cache keys on, and the form answers are stored in.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/llm/chat_model.hpp"
#include "kecra/llm/embedder.hpp"

namespace kecra::llm {

// Version of the canonical request and stored answer formats; bump it when either changes so
// that old cache entries are no longer found.
inline constexpr int kCacheSchemaVersion = 1;

inline constexpr const char* kChatEndpoint = "chat/completions";
inline constexpr const char* kEmbeddingsEndpoint = "embeddings";

// The body of POST /chat/completions for `request` (unset optionals are left out).
nlohmann::json ChatRequestBody(const ChatRequest& request);

// The body of POST /embeddings: {"model":..,"input":[..],"encoding_format":"float"[,"dimensions":..]}.
nlohmann::json EmbeddingRequestBody(const std::string& model, const std::vector<std::string>& texts,
                                    std::optional<int> dimensions);

// Canonical form of a request for the cache: {"cache_schema":N,"endpoint":..,"request":body}.
// Holds what changes the answer (model, messages, sampling, response format) and nothing else:
// no base URL, key, timeouts or retry settings.
nlohmann::json CanonicalChatRequest(const ChatRequest& request);
// Canonical form of an embeddings request for the cache; `model_id` is Embedder::ModelId().
nlohmann::json CanonicalEmbeddingRequest(const std::string& model_id,
                                         const std::vector<std::string>& texts);

// SHA-256 hex of the compact dump of `canonical` (object keys sorted, so the same request always
// gives the same key).
std::string CacheKey(const nlohmann::json& canonical);

// A ChatResponse as stored in the cache, and back (latency_s and attempts are kept as recorded).
nlohmann::json ChatResponseToJson(const ChatResponse& response);
// Throws LlmError(kMalformedResponse) when `json` is not a stored ChatResponse.
ChatResponse ChatResponseFromJson(const nlohmann::json& json);
// Embeddings as stored in the cache, and back.
nlohmann::json EmbeddingsToJson(const Embeddings& embeddings);
// Throws LlmError(kMalformedResponse) when `json` is not stored Embeddings.
Embeddings EmbeddingsFromJson(const nlohmann::json& json);

}  // namespace kecra::llm
