// libcurl POST of JSON with retries, shared by the OpenAI-compatible chat model and embedder.
// Private to the llm component.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/llm/llm_error.hpp"
#include "kecra/llm/openai_client.hpp"

namespace kecra::llm::detail {

// A successful (2xx) answer, parsed.
struct HttpJsonAnswer {
  nlohmann::json body;
  int attempts = 0;        // HTTP attempts made, >= 1
  double latency_s = 0.0;  // wall time including the waits between attempts, s
  std::vector<LlmFault> faults;  // the attempts that failed before this answer (retried)
};

// What one attempt produced.
// The most bytes of one answer read from a server (docs/limits.md): a chat answer of the Table 1
// prompts is a few KB, an embeddings batch a few hundred KB.
inline constexpr std::size_t kMaxResponseBytes = 16u << 20;

struct HttpAttempt {
  int curl_code = 0;  // CURLcode; 0 = an HTTP answer arrived
  std::string curl_message;
  long status = 0;  // HTTP status, 0 without an answer
  std::string body;
  std::optional<double> retry_after_s;  // from retry-after-ms or Retry-After
  bool oversize = false;                 // the body passed kMaxResponseBytes and was cut off
};

// Sends JSON to {base_url}/{endpoint}; thread safe.
class HttpJsonClient {
 public:
  // `config` must be valid (OpenAiConfig::Validate).
  explicit HttpJsonClient(OpenAiConfig config);

  // POSTs `body`, retrying as config.retry says; returns the parsed JSON of a 2xx answer. Throws
  // LlmError (kind by HTTP status or transport failure, with the server's message) otherwise.
  HttpJsonAnswer Post(const std::string& endpoint, const nlohmann::json& body);

  // The base URL without a trailing slash.
  const std::string& base_url() const { return base_url_; }

 private:
  struct AttemptFailure;
  HttpAttempt PostOnce(const std::string& url, const std::string& payload) const;
  // What `attempt` (number `attempts` of a call to `endpoint`) came to: nothing for a 2xx JSON
  // object, which is parsed into `body` (with the key scrubbed), else why it failed and whether
  // the same request may be sent again.
  std::optional<AttemptFailure> Judge(HttpAttempt& attempt, const std::string& endpoint, int attempts, nlohmann::json& body) const;
  // Wait before retry number `retry` (1 = the first retry).
  std::chrono::milliseconds Backoff(int retry, const std::optional<double>& retry_after_s);
  // `text` with every occurrence of the API key replaced by "***".
  std::string Scrub(std::string text) const;
  // Scrub(text) with bytes that are not UTF-8 replaced (U+FFFD): server text fit for records.
  std::string Clean(const std::string& text) const;

  OpenAiConfig config_;
  std::string base_url_;
  std::mutex rng_mutex_;
  std::mt19937_64 rng_;
};

// The message an OpenAI-compatible server put in an error body ({"error":{"message":..}},
// {"error":".."}, {"message":..} or {"detail":..}), else the body; at most 200 bytes (core's
// Abbreviated), with bytes that are not UTF-8 replaced.
std::string ServerErrorMessage(const std::string& body);

// Seconds to wait from the value of a Retry-After header: a number of seconds or an HTTP date.
std::optional<double> ParseRetryAfter(const std::string& value);

}  // namespace kecra::llm::detail
