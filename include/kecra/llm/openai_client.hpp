// The OpenAI-compatible backend over libcurl: POST {base_url}/chat/completions and
// {base_url}/embeddings. Works with OpenAI, vLLM, llama.cpp's server and Ollama's /v1 API.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "kecra/llm/chat_model.hpp"
#include "kecra/llm/embedder.hpp"

namespace kecra::llm {

namespace detail {
class HttpJsonClient;  // libcurl POST with retries (src/llm/http_json_client.hpp)
}  // namespace detail

inline constexpr const char* kOpenAiDefaultBaseUrl = "https://api.openai.com/v1";

// When and how long to wait before trying a failed HTTP call again. Retried: 408, 409, 429, 5xx,
// and (if retry_transport_errors) refused connections and timeouts. Never retried: other 4xx.
struct RetryPolicy {
  int max_attempts = 4;                                  // attempts in all, >= 1
  std::chrono::milliseconds initial_backoff{500};        // wait before the second attempt
  double backoff_multiplier = 2.0;                       // growth per attempt, >= 1
  std::chrono::milliseconds max_backoff{20000};          // cap on the exponential wait
  double jitter = 0.25;                                  // wait *= 1 + U(-jitter, +jitter), in [0, 1)
  std::chrono::milliseconds max_retry_after{60000};      // a longer Retry-After falls back to back-off
  bool retry_transport_errors = true;                    // retry refused connections and timeouts
  std::uint64_t seed = 0x6b656372614c4c4dULL;            // seeds the jitter's local generator

  // Throws InputError naming the field when a value is out of range.
  void Validate() const;
};

// Where and how to reach the server. The API key is held only here and sent only in the
// Authorization header; it is never logged, printed, cached or written to results.
struct OpenAiConfig {
  std::string base_url = kOpenAiDefaultBaseUrl;  // up to and including the version, e.g. ".../v1"
  std::string api_key;                           // empty: no Authorization header
  std::string embedding_model = "text-embedding-3-small";
  std::optional<int> embedding_dimensions;       // OpenAI's `dimensions` (text-embedding-3 only)
  int embedding_batch_size = 256;                // texts per /embeddings request
  std::chrono::milliseconds connect_timeout{10000};
  std::chrono::milliseconds total_timeout{120000};  // per attempt, including the transfer
  RetryPolicy retry;

  // Defaults overridden by OPENAI_BASE_URL and OPENAI_API_KEY where they are set and not empty.
  static OpenAiConfig FromEnvironment();
  // True when the base URL is OpenAI's own API, which always needs a key.
  bool IsOpenAiApi() const;
  // Throws InputError when the configuration cannot work: a base URL that is not http(s),
  // timeouts <= 0, a bad retry policy or batch size. The key is checked by RequireKey.
  void Validate() const;
  // Throws InputError telling the user to set OPENAI_API_KEY when the key is empty and the base
  // URL is OpenAI's API. (Calls made without a key fail with LlmErrorKind::kAuth instead.)
  void RequireKey() const;
};

// The answer in a chat-completions response body (`choices[0].message.content`, the finish
// reason, the model, the usage; latency and attempts left 0). Throws LlmError: kMalformedResponse
// (naming `url` and what is missing) for a body that is not one, kTruncated for finish_reason
// "length", kEmptyAnswer for a blank answer.
ChatResponse ParseChatCompletion(const nlohmann::json& body, const ChatRequest& request, const std::string& url);

// Chat completions from an OpenAI-compatible server.
class OpenAiChatModel final : public ChatModel {
 public:
  // Validates `config` (throws InputError).
  explicit OpenAiChatModel(OpenAiConfig config);
  ~OpenAiChatModel() override;

  ChatResponse Complete(const ChatRequest& request) override;
  std::string Describe() const override;

 private:
  std::unique_ptr<detail::HttpJsonClient> client_;
};

// Embeddings from an OpenAI-compatible server; vectors are L2-normalised on arrival.
class OpenAiEmbedder final : public Embedder {
 public:
  // Validates `config` (throws InputError).
  explicit OpenAiEmbedder(OpenAiConfig config);
  ~OpenAiEmbedder() override;

  Embeddings Embed(const std::vector<std::string>& texts) override;
  std::string ModelId() const override;
  int Dimension() const override;

 private:
  std::optional<int> dimensions_;
  std::string model_;
  int batch_size_;
  std::atomic<int> observed_dimension_{0};  // length of the vectors of the last answer
  std::unique_ptr<detail::HttpJsonClient> client_;
};

}  // namespace kecra::llm
