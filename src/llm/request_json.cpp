#include "kecra/llm/request_json.hpp"

#include "kecra/core/sha256.hpp"
#include "kecra/llm/llm_error.hpp"

namespace kecra::llm {
namespace {

nlohmann::json UsageToJson(const TokenUsage& usage) {
  return {{"prompt_tokens", usage.prompt_tokens},
          {"completion_tokens", usage.completion_tokens},
          {"total_tokens", usage.total_tokens}};
}

TokenUsage UsageFromJson(const nlohmann::json& json) {
  TokenUsage usage;
  usage.prompt_tokens = json.value("prompt_tokens", std::int64_t{0});
  usage.completion_tokens = json.value("completion_tokens", std::int64_t{0});
  usage.total_tokens = json.value("total_tokens", std::int64_t{0});
  return usage;
}

}  // namespace

nlohmann::json ChatRequestBody(const ChatRequest& request) {
  nlohmann::json messages = nlohmann::json::array();
  for (const ChatMessage& message : request.messages) {
    messages.push_back({{"role", RoleName(message.role)}, {"content", message.content}});
  }
  nlohmann::json body = {{"model", request.model}, {"messages", std::move(messages)}};
  if (request.temperature) body["temperature"] = *request.temperature;
  if (request.top_p) body["top_p"] = *request.top_p;
  if (request.seed) body["seed"] = *request.seed;
  if (request.max_tokens) body["max_tokens"] = *request.max_tokens;
  if (!request.stop.empty()) body["stop"] = request.stop;
  switch (request.response_format.type) {
    case ResponseFormat::Type::kText:
      break;
    case ResponseFormat::Type::kJsonObject:
      body["response_format"] = {{"type", "json_object"}};
      break;
    case ResponseFormat::Type::kJsonSchema:
      body["response_format"] = {
          {"type", "json_schema"},
          {"json_schema",
           {{"name", request.response_format.schema_name},
            {"schema", request.response_format.schema},
            {"strict", request.response_format.strict}}}};
      break;
  }
  return body;
}

nlohmann::json EmbeddingRequestBody(const std::string& model, const std::vector<std::string>& texts,
                                    std::optional<int> dimensions) {
  nlohmann::json body = {{"model", model}, {"input", texts}, {"encoding_format", "float"}};
  if (dimensions) body["dimensions"] = *dimensions;
  return body;
}

nlohmann::json CanonicalChatRequest(const ChatRequest& request) {
  return {{"cache_schema", kCacheSchemaVersion},
          {"endpoint", kChatEndpoint},
          {"request", ChatRequestBody(request)}};
}

nlohmann::json CanonicalEmbeddingRequest(const std::string& model_id,
                                         const std::vector<std::string>& texts) {
  return {{"cache_schema", kCacheSchemaVersion},
          {"endpoint", kEmbeddingsEndpoint},
          {"request", {{"model", model_id}, {"input", texts}}}};
}

std::string CacheKey(const nlohmann::json& canonical) {
  // dump() of nlohmann::json sorts object keys and prints numbers in their shortest exact form.
  return Sha256Hex(canonical.dump());
}

nlohmann::json ChatResponseToJson(const ChatResponse& response) {
  return {{"text", response.text},
          {"finish_reason", response.finish_reason},
          {"model", response.model},
          {"usage", UsageToJson(response.usage)},
          {"latency_s", response.latency_s},
          {"attempts", response.attempts}};
}

ChatResponse ChatResponseFromJson(const nlohmann::json& json) {
  try {
    ChatResponse response;
    response.text = json.at("text").get<std::string>();
    response.finish_reason = json.at("finish_reason").get<std::string>();
    response.model = json.at("model").get<std::string>();
    response.usage = UsageFromJson(json.at("usage"));
    response.latency_s = json.at("latency_s").get<double>();
    response.attempts = json.at("attempts").get<int>();
    return response;
  } catch (const nlohmann::json::exception& e) {
    throw LlmError(LlmErrorKind::kMalformedResponse,
                   std::string("stored chat answer in the cache is unreadable: ") + e.what());
  }
}

nlohmann::json EmbeddingsToJson(const Embeddings& embeddings) {
  return {{"vectors", embeddings.vectors},
          {"usage", UsageToJson(embeddings.usage)},
          {"latency_s", embeddings.latency_s}};
}

Embeddings EmbeddingsFromJson(const nlohmann::json& json) {
  try {
    Embeddings embeddings;
    embeddings.vectors = json.at("vectors").get<std::vector<std::vector<float>>>();
    embeddings.usage = UsageFromJson(json.at("usage"));
    embeddings.latency_s = json.at("latency_s").get<double>();
    return embeddings;
  } catch (const nlohmann::json::exception& e) {
    throw LlmError(LlmErrorKind::kMalformedResponse,
                   std::string("stored embeddings in the cache are unreadable: ") + e.what());
  }
}

}  // namespace kecra::llm
