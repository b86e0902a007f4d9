#include "http_json_client.hpp"

#include <curl/curl.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <thread>

#include "kecra/core/log.hpp"
#include "kecra/core/text.hpp"
#include "kecra/llm/llm_error.hpp"

namespace kecra::llm::detail {
namespace {

void InitCurlOnce() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

// Appends to the attempt's body up to kMaxResponseBytes; past it, stops the transfer (libcurl
// sees a short write) and marks the attempt oversize.
std::size_t AppendBody(char* data, std::size_t size, std::size_t count, void* user) {
  auto* attempt = static_cast<HttpAttempt*>(user);
  if (attempt->body.size() + size * count > kMaxResponseBytes) {
    attempt->oversize = true;
    return 0;
  }
  attempt->body.append(data, size * count);
  return size * count;
}

// Reads retry-after-ms and Retry-After from the answer's headers.
std::size_t ReadHeader(char* data, std::size_t size, std::size_t count, void* user) {
  auto* attempt = static_cast<HttpAttempt*>(user);
  const std::string line(data, size * count);
  const auto colon = line.find(':');
  if (colon == std::string::npos) {
    if (line.rfind("HTTP/", 0) == 0) attempt->retry_after_s.reset();  // a new answer begins
    return size * count;
  }
  const std::string name = Lower(Trim(line.substr(0, colon)));
  const std::string value = Trim(line.substr(colon + 1));
  if (name == "retry-after-ms") {
    char* end = nullptr;
    const double ms = std::strtod(value.c_str(), &end);
    if (end != value.c_str() && std::isfinite(ms) && ms >= 0) attempt->retry_after_s = ms / 1000.0;
  } else if (name == "retry-after" && !attempt->retry_after_s) {
    attempt->retry_after_s = ParseRetryAfter(value);
  }
  return size * count;
}

bool IsRetryableStatus(long status) {
  return status == 408 || status == 409 || status == 429 || (status >= 500 && status <= 599);
}

bool IsTransportRetryable(int code) {
  switch (static_cast<CURLcode>(code)) {
    case CURLE_COULDNT_CONNECT:
    case CURLE_COULDNT_RESOLVE_HOST:
    case CURLE_OPERATION_TIMEDOUT:
    case CURLE_GOT_NOTHING:
    case CURLE_SEND_ERROR:
    case CURLE_RECV_ERROR:
    case CURLE_PARTIAL_FILE:
      return true;
    default:
      return false;
  }
}

std::string AttemptsText(int attempts) {
  return attempts == 1 ? "1 attempt" : std::to_string(attempts) + " attempts";
}

}  // namespace

std::string ServerErrorMessage(const std::string& body) {
  const nlohmann::json json = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  std::string message;
  if (json.is_object()) {
    const nlohmann::json* error = json.contains("error") ? &json["error"] : nullptr;
    if (error && error->is_object() && error->contains("message") && (*error)["message"].is_string()) {
      message = (*error)["message"].get<std::string>();
    } else if (error && error->is_string()) {
      message = error->get<std::string>();
    } else if (json.contains("message") && json["message"].is_string()) {
      message = json["message"].get<std::string>();
    } else if (json.contains("detail")) {
      message = json["detail"].is_string() ? json["detail"].get<std::string>() : json["detail"].dump();
    }
  }
  if (message.empty()) message = Trim(body);
  if (message.empty()) return "(empty body)";
  return ValidUtf8(Abbreviated(message, 200));  // a server may send anything, of any length
}

std::optional<double> ParseRetryAfter(const std::string& value) {
  const std::string text = Trim(value);
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double seconds = std::strtod(text.c_str(), &end);
  if (end != text.c_str() && *end == '\0') {
    if (std::isfinite(seconds) && seconds >= 0) return seconds;
    return std::nullopt;
  }
  const std::time_t when = curl_getdate(text.c_str(), nullptr);
  if (when < 0) return std::nullopt;
  return std::max(0.0, std::difftime(when, std::time(nullptr)));
}

HttpJsonClient::HttpJsonClient(OpenAiConfig config)
    : config_(std::move(config)), base_url_(config_.base_url), rng_(config_.retry.seed) {
  while (!base_url_.empty() && base_url_.back() == '/') base_url_.pop_back();
  InitCurlOnce();
}

std::string HttpJsonClient::Scrub(std::string text) const {
  const std::string& key = config_.api_key;
  if (!key.empty()) {
    for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at)) text.replace(at, key.size(), "***");
  }
  return text;
}

std::string HttpJsonClient::Clean(const std::string& text) const { return ValidUtf8(Scrub(text)); }

HttpAttempt HttpJsonClient::PostOnce(const std::string& url, const std::string& payload) const {
  HttpAttempt attempt;
  CURL* curl = curl_easy_init();
  if (curl == nullptr) {
    attempt.curl_code = CURLE_FAILED_INIT;
    attempt.curl_message = "libcurl could not create a handle";
    return attempt;
  }
  curl_slist* headers = nullptr;
  headers = curl_slist_append(headers, "Content-Type: application/json");
  headers = curl_slist_append(headers, "Accept: application/json");
  headers = curl_slist_append(headers, "User-Agent: kecra");
  if (!config_.api_key.empty()) {
    const std::string auth = "Authorization: Bearer " + config_.api_key;
    headers = curl_slist_append(headers, auth.c_str());
  }
  char error_buffer[CURL_ERROR_SIZE] = {0};
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_POST, 1L);
  curl_easy_setopt(curl, CURLOPT_POSTFIELDS, payload.data());
  curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(payload.size()));
  curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, AppendBody);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &attempt);
  curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, ReadHeader);
  curl_easy_setopt(curl, CURLOPT_HEADERDATA, &attempt);
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, error_buffer);
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);  // thread safe timeouts
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, static_cast<long>(config_.connect_timeout.count()));
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, static_cast<long>(config_.total_timeout.count()));
  curl_easy_setopt(curl, CURLOPT_ACCEPT_ENCODING, "");  // whatever libcurl can decode
  if (std::getenv("no_proxy") == nullptr && std::getenv("NO_PROXY") == nullptr) {
    curl_easy_setopt(curl, CURLOPT_NOPROXY, "localhost,127.0.0.1,::1");  // local servers direct
  }
  const CURLcode code = curl_easy_perform(curl);
  attempt.curl_code = code;
  if (code == CURLE_OK) {
    curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &attempt.status);
  } else {
    attempt.curl_message = error_buffer[0] != '\0' ? error_buffer : curl_easy_strerror(code);
  }
  curl_slist_free_all(headers);
  curl_easy_cleanup(curl);
  return attempt;
}

std::chrono::milliseconds HttpJsonClient::Backoff(int retry,
                                                  const std::optional<double>& retry_after_s) {
  const RetryPolicy& policy = config_.retry;
  if (retry_after_s) {
    const double ms = *retry_after_s * 1000.0;
    if (ms <= static_cast<double>(policy.max_retry_after.count())) {
      return std::chrono::milliseconds(static_cast<std::int64_t>(std::ceil(ms)));
    }
  }
  double ms = static_cast<double>(policy.initial_backoff.count()) *
              std::pow(policy.backoff_multiplier, retry - 1);
  ms = std::min(ms, static_cast<double>(policy.max_backoff.count()));
  double factor = 1.0;
  if (policy.jitter > 0) {
    std::lock_guard<std::mutex> lock(rng_mutex_);
    std::uniform_real_distribution<double> uniform(-policy.jitter, policy.jitter);
    factor += uniform(rng_);
  }
  return std::chrono::milliseconds(static_cast<std::int64_t>(std::llround(ms * factor)));
}

// What one attempt of Post came to when it was not a usable answer.
struct HttpJsonClient::AttemptFailure {
  LlmErrorKind kind;
  std::string message;  // for the user, naming the server and the endpoint
  std::string short_message;  // for the call's fault record
  int http_status = 0;
  bool retryable = false;
};

std::optional<HttpJsonClient::AttemptFailure> HttpJsonClient::Judge(HttpAttempt& attempt, const std::string& endpoint, int attempts,
                                                                   nlohmann::json& body) const {
  const std::string after = " (" + AttemptsText(attempts) + ")";
  if (attempt.oversize) {
    return AttemptFailure{LlmErrorKind::kMalformedResponse,
                          "the LLM server at " + base_url_ + " answered " + endpoint + " with more than " + std::to_string(kMaxResponseBytes) +
                              " bytes (docs/limits.md); the answer was not read",
                          "an answer over " + std::to_string(kMaxResponseBytes) + " bytes", static_cast<int>(attempt.status), false};
  }
  if (attempt.curl_code != CURLE_OK) {
    const std::string curl_says = Clean(attempt.curl_message);
    const bool retryable = config_.retry.retry_transport_errors && IsTransportRetryable(attempt.curl_code);
    if (attempt.curl_code == CURLE_OPERATION_TIMEDOUT) {
      return AttemptFailure{LlmErrorKind::kTimeout,
                            "the LLM server at " + base_url_ + " did not answer " + endpoint + " in time (connect timeout " +
                                std::to_string(config_.connect_timeout.count()) + " ms, total timeout " +
                                std::to_string(config_.total_timeout.count()) + " ms)" + after + ": " + curl_says,
                            curl_says, 0, retryable};
    }
    return AttemptFailure{LlmErrorKind::kUnreachable,
                          "cannot reach the LLM server at " + base_url_ + " (" + endpoint + "): " + curl_says + after +
                              "; is it running and is the base URL right?",
                          curl_says, 0, retryable};
  }
  const long status = attempt.status;
  const int http_status = static_cast<int>(status);
  if (status < 200 || status >= 300) {
    const std::string server_says = Clean(ServerErrorMessage(attempt.body));
    const std::string where = "the LLM server at " + base_url_ + " (" + endpoint + ")";
    const std::string code = "HTTP " + std::to_string(status);
    const std::string short_message = code + ": " + server_says;
    const bool retryable = IsRetryableStatus(status);
    if (status == 401 || status == 403) {
      return AttemptFailure{LlmErrorKind::kAuth, where + " refused the credentials (" + code + "): " + server_says + "; check OPENAI_API_KEY",
                            short_message, http_status, false};
    }
    if (status == 429) {
      return AttemptFailure{LlmErrorKind::kRateLimited, where + " is rate limiting (" + code + ", " + AttemptsText(attempts) + "): " + server_says,
                            short_message, http_status, true};
    }
    if (status == 408) {
      return AttemptFailure{LlmErrorKind::kTimeout, where + " timed out (" + code + ", " + AttemptsText(attempts) + "): " + server_says,
                            short_message, http_status, true};
    }
    if (retryable) {
      return AttemptFailure{LlmErrorKind::kServer, where + " failed (" + code + ", " + AttemptsText(attempts) + "): " + server_says,
                            short_message, http_status, true};
    }
    return AttemptFailure{LlmErrorKind::kBadRequest, where + " rejected the request (" + code + "): " + server_says, short_message,
                          http_status, false};
  }
  // The key never gets further than the transport: a server that echoes it gets it stored as ***.
  attempt.body = Scrub(std::move(attempt.body));
  body = nlohmann::json::parse(attempt.body, nullptr, /*allow_exceptions=*/false);
  if (body.is_discarded() || !body.is_object()) {
    // Bytes that are not JSON in a 2xx answer were garbled on the way (a proxy, a dropped
    // stream): the same request is sent again, as for a 5xx.
    const std::string prefix = ValidUtf8(Abbreviated(attempt.body, 120));
    return AttemptFailure{LlmErrorKind::kMalformedResponse,
                          "the LLM server at " + base_url_ + " answered " + endpoint + " with something that is not a JSON object (HTTP " +
                              std::to_string(status) + ", " + std::to_string(attempt.body.size()) + " bytes" + after + "): '" + prefix + "'",
                          "not JSON (" + std::to_string(attempt.body.size()) + " bytes): '" + ValidUtf8(Abbreviated(attempt.body, 60)) + "'", http_status, true};
  }
  return std::nullopt;
}

HttpJsonAnswer HttpJsonClient::Post(const std::string& endpoint, const nlohmann::json& body) {
  const std::string url = base_url_ + "/" + endpoint;
  if (config_.api_key.empty() && config_.IsOpenAiApi()) {
    throw LlmError(LlmErrorKind::kAuth, "no API key for " + url +
                                            ": set OPENAI_API_KEY (it is read from the environment)");
  }
  const std::string payload = body.dump();
  const auto start = std::chrono::steady_clock::now();
  const int max_attempts = std::max(1, config_.retry.max_attempts);
  HttpJsonAnswer answer;
  for (int attempts = 1;; ++attempts) {
    HttpAttempt attempt = PostOnce(url, payload);
    const std::optional<AttemptFailure> failure = Judge(attempt, endpoint, attempts, answer.body);
    if (!failure) {
      answer.attempts = attempts;
      answer.latency_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return answer;
    }
    answer.faults.push_back({attempts, failure->kind, failure->http_status, Abbreviated(failure->short_message, 200), 0.0});
    if (!failure->retryable || attempts >= max_attempts) {
      throw LlmError(failure->kind, failure->message, failure->http_status, std::move(answer.faults));
    }
    const std::chrono::milliseconds wait = Backoff(attempts, attempt.retry_after_s);
    answer.faults.back().wait_s = static_cast<double>(wait.count()) / 1000.0;
    Log().warn("LLM call {} failed ({}); retry {} of {} in {} ms", url, answer.faults.back().message, attempts, max_attempts - 1,
               wait.count());
    std::this_thread::sleep_for(wait);
  }
}

}  // namespace kecra::llm::detail
