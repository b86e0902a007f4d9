#include "kecra/llm/openai_client.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>

#include "http_json_client.hpp"
#include "kecra/core/error.hpp"
#include "kecra/core/text.hpp"
#include "kecra/llm/llm_error.hpp"
#include "kecra/llm/request_json.hpp"

namespace kecra::llm {
namespace {

std::string EnvOrEmpty(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::string(value) : std::string();
}

LlmError Malformed(const std::string& base_url, const std::string& endpoint,
                   const std::string& what) {
  return LlmError(LlmErrorKind::kMalformedResponse,
                  "the LLM server at " + base_url + " sent a " + endpoint +
                      " answer that is not in OpenAI's format: " + what);
}

TokenUsage ReadUsage(const nlohmann::json& body) {
  TokenUsage usage;
  if (!body.contains("usage") || !body["usage"].is_object()) return usage;
  const nlohmann::json& json = body["usage"];
  auto read = [&json](const char* name) -> std::int64_t {
    return json.contains(name) && json[name].is_number_integer() ? json[name].get<std::int64_t>() : 0;
  };
  usage.prompt_tokens = read("prompt_tokens");
  usage.completion_tokens = read("completion_tokens");
  usage.total_tokens = read("total_tokens");
  if (usage.total_tokens == 0) usage.total_tokens = usage.prompt_tokens + usage.completion_tokens;
  return usage;
}

bool IsBlank(const std::string& text) {
  return text.find_first_not_of(" \t\r\n") == std::string::npos;
}

}  // namespace

void RetryPolicy::Validate() const {
  if (max_attempts < 1) {
    throw InputError("retry policy: max_attempts " + std::to_string(max_attempts) + " must be >= 1");
  }
  if (initial_backoff.count() < 0 || max_backoff.count() < 0 || max_retry_after.count() < 0) {
    throw InputError("retry policy: back-off times must not be negative");
  }
  if (!(backoff_multiplier >= 1.0)) {
    throw InputError("retry policy: backoff_multiplier " + std::to_string(backoff_multiplier) +
                     " must be >= 1");
  }
  if (!(jitter >= 0.0 && jitter < 1.0)) {
    throw InputError("retry policy: jitter " + std::to_string(jitter) + " must be in [0, 1)");
  }
}

OpenAiConfig OpenAiConfig::FromEnvironment() {
  OpenAiConfig config;
  if (std::string url = EnvOrEmpty("OPENAI_BASE_URL"); !url.empty()) config.base_url = url;
  config.api_key = EnvOrEmpty("OPENAI_API_KEY");
  return config;
}

bool OpenAiConfig::IsOpenAiApi() const {
  return base_url.find("://api.openai.com") != std::string::npos;
}

void OpenAiConfig::Validate() const {
  if (base_url.rfind("http://", 0) != 0 && base_url.rfind("https://", 0) != 0) {
    throw InputError("LLM base URL '" + base_url +
                     "' must start with http:// or https:// (e.g. http://127.0.0.1:8000/v1)");
  }
  if (connect_timeout.count() <= 0 || total_timeout.count() <= 0) {
    throw InputError("LLM timeouts must be positive (connect " +
                     std::to_string(connect_timeout.count()) + " ms, total " +
                     std::to_string(total_timeout.count()) + " ms)");
  }
  if (embedding_batch_size < 1) {
    throw InputError("embedding batch size " + std::to_string(embedding_batch_size) +
                     " must be >= 1");
  }
  if (embedding_dimensions && *embedding_dimensions < 1) {
    throw InputError("embedding dimensions " + std::to_string(*embedding_dimensions) +
                     " must be >= 1");
  }
  retry.Validate();
}

void OpenAiConfig::RequireKey() const {
  if (api_key.empty() && IsOpenAiApi()) {
    throw InputError("no API key for " + base_url +
                     ": set the environment variable OPENAI_API_KEY (or use --base-url for a "
                     "local server that needs none)");
  }
}

OpenAiChatModel::OpenAiChatModel(OpenAiConfig config) {
  config.Validate();
  client_ = std::make_unique<detail::HttpJsonClient>(std::move(config));
}

OpenAiChatModel::~OpenAiChatModel() = default;

std::string OpenAiChatModel::Describe() const { return "openai(" + client_->base_url() + ")"; }

ChatResponse ParseChatCompletion(const nlohmann::json& body, const ChatRequest& request, const std::string& url) {
  if (!body.is_object() || !body.contains("choices") || !body["choices"].is_array() || body["choices"].empty()) {
    throw Malformed(url, kChatEndpoint, "no \"choices\" array (body starts '" + Abbreviated(body.dump(), 120) + "')");
  }
  const nlohmann::json& choice = body["choices"][0];
  if (!choice.is_object() || !choice.contains("message") || !choice["message"].is_object()) {
    throw Malformed(url, kChatEndpoint, "choices[0] has no \"message\" object");
  }
  const nlohmann::json& message = choice["message"];
  ChatResponse response;
  if (message.contains("content") && message["content"].is_string()) {
    response.text = message["content"].get<std::string>();
  } else if (message.contains("content") && !message["content"].is_null()) {
    throw Malformed(url, kChatEndpoint, "choices[0].message.content is not a string");
  }
  if (choice.contains("finish_reason") && choice["finish_reason"].is_string()) {
    response.finish_reason = choice["finish_reason"].get<std::string>();
  }
  response.model = body.contains("model") && body["model"].is_string() ? body["model"].get<std::string>() : request.model;
  response.usage = ReadUsage(body);
  if (response.finish_reason == "length") {
    throw LlmError(LlmErrorKind::kTruncated,
                   "model '" + request.model + "' stopped at the token limit (finish_reason \"length\", max_tokens " +
                       (request.max_tokens ? std::to_string(*request.max_tokens) : "unset") + ", " +
                       std::to_string(response.usage.completion_tokens) + " tokens generated): the answer is incomplete");
  }
  if (IsBlank(response.text)) {
    throw LlmError(LlmErrorKind::kEmptyAnswer,
                   "model '" + request.model + "' returned an empty answer (finish_reason \"" + response.finish_reason + "\")");
  }
  return response;
}

ChatResponse OpenAiChatModel::Complete(const ChatRequest& request) {
  request.Validate();
  detail::HttpJsonAnswer answer = client_->Post(kChatEndpoint, ChatRequestBody(request));
  ChatResponse response;
  try {
    response = ParseChatCompletion(answer.body, request, client_->base_url());
  } catch (const LlmError& e) {  // the last attempt's answer was not a usable one: a fault too
    answer.faults.push_back({answer.attempts, e.kind(), e.http_status(), Abbreviated(e.what(), 200), 0.0});
    throw LlmError(e.kind(), e.what(), e.http_status(), std::move(answer.faults));
  }
  response.latency_s = answer.latency_s;
  response.attempts = answer.attempts;
  response.faults = std::move(answer.faults);
  return response;
}

OpenAiEmbedder::OpenAiEmbedder(OpenAiConfig config)
    : dimensions_(config.embedding_dimensions),
      model_(config.embedding_model),
      batch_size_(config.embedding_batch_size) {
  config.Validate();
  if (model_.empty()) throw InputError("no embedding model given");
  client_ = std::make_unique<detail::HttpJsonClient>(std::move(config));
}

OpenAiEmbedder::~OpenAiEmbedder() = default;

std::string OpenAiEmbedder::ModelId() const {
  return dimensions_ ? model_ + "/" + std::to_string(*dimensions_) : model_;
}

int OpenAiEmbedder::Dimension() const {
  if (dimensions_) return *dimensions_;
  return observed_dimension_.load();
}

Embeddings OpenAiEmbedder::Embed(const std::vector<std::string>& texts) {
  Embeddings result;
  result.vectors.reserve(texts.size());
  const std::string& url = client_->base_url();
  for (std::size_t begin = 0; begin < texts.size(); begin += static_cast<std::size_t>(batch_size_)) {
    const std::size_t end = std::min(texts.size(), begin + static_cast<std::size_t>(batch_size_));
    const std::vector<std::string> batch(texts.begin() + static_cast<std::ptrdiff_t>(begin),
                                         texts.begin() + static_cast<std::ptrdiff_t>(end));
    const detail::HttpJsonAnswer answer =
        client_->Post(kEmbeddingsEndpoint, EmbeddingRequestBody(model_, batch, dimensions_));
    const nlohmann::json& body = answer.body;
    if (!body.contains("data") || !body["data"].is_array()) {
      throw Malformed(url, kEmbeddingsEndpoint, "no \"data\" array");
    }
    if (body["data"].size() != batch.size()) {
      throw Malformed(url, kEmbeddingsEndpoint,
                      std::to_string(body["data"].size()) + " embeddings for " +
                          std::to_string(batch.size()) + " inputs");
    }
    std::map<std::size_t, std::vector<float>> by_index;
    for (std::size_t i = 0; i < body["data"].size(); ++i) {
      const nlohmann::json& item = body["data"][i];
      if (!item.is_object() || !item.contains("embedding") || !item["embedding"].is_array()) {
        throw Malformed(url, kEmbeddingsEndpoint, "data[" + std::to_string(i) + "] has no \"embedding\" array");
      }
      std::size_t index = i;  // position when the server sends no index
      if (item.contains("index")) {
        if (!item["index"].is_number_unsigned() && !item["index"].is_number_integer()) {
          throw Malformed(url, kEmbeddingsEndpoint, "data[" + std::to_string(i) + "].index is not an integer");
        }
        const std::int64_t raw = item["index"].get<std::int64_t>();
        if (raw < 0 || static_cast<std::size_t>(raw) >= batch.size()) {
          throw Malformed(url, kEmbeddingsEndpoint,
                          "data[" + std::to_string(i) + "].index " + std::to_string(raw) +
                              " is outside [0, " + std::to_string(batch.size()) + ")");
        }
        index = static_cast<std::size_t>(raw);
      }
      std::vector<float> vector;
      vector.reserve(item["embedding"].size());
      for (const nlohmann::json& value : item["embedding"]) {
        if (!value.is_number()) {
          throw Malformed(url, kEmbeddingsEndpoint,
                          "data[" + std::to_string(i) + "].embedding holds a non-number");
        }
        vector.push_back(value.get<float>());
      }
      if (vector.empty()) {
        throw Malformed(url, kEmbeddingsEndpoint, "data[" + std::to_string(i) + "].embedding is empty");
      }
      NormalizeL2(vector);
      if (!by_index.emplace(index, std::move(vector)).second) {
        throw Malformed(url, kEmbeddingsEndpoint, "index " + std::to_string(index) + " appears twice");
      }
    }
    const std::size_t dimension = by_index.begin()->second.size();
    for (auto& [index, vector] : by_index) {
      if (vector.size() != dimension) {
        throw Malformed(url, kEmbeddingsEndpoint,
                        "vectors of different lengths (" + std::to_string(dimension) + " and " +
                            std::to_string(vector.size()) + ")");
      }
      result.vectors.push_back(std::move(vector));
    }
    observed_dimension_.store(static_cast<int>(dimension));
    result.usage.prompt_tokens += ReadUsage(body).prompt_tokens;
    result.usage.total_tokens += ReadUsage(body).total_tokens;
    result.latency_s += answer.latency_s;
  }
  return result;
}

}  // namespace kecra::llm
