// Errors of the LLM layer. Every failure of a model call is an LlmError with a closed kind, so that
// the agent can decide whether to retry or to count the episode as an LLM error; the message is
// written for a user (what failed, where, what the server said) and never contains the API key.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/core/enum_names.hpp"
#include "kecra/core/error.hpp"

namespace kecra::llm {

// What went wrong in a model call. Closed: the agent and the results database switch on it.
enum class LlmErrorKind {
  kUnreachable,        // no connection to the server (refused, DNS failure, TLS failure)
  kTimeout,            // the connect or total timeout expired, or the server answered 408
  kAuth,               // 401 or 403: missing, wrong or unauthorised API key
  kRateLimited,        // 429 after the retries were spent
  kServer,             // 5xx or 409 after the retries were spent
  kBadRequest,         // any other 4xx: unknown model, bad parameter, context too long
  kMalformedResponse,  // the answer is not the JSON an OpenAI-compatible server sends
  kTruncated,          // finish_reason "length": the answer hit max_tokens
  kEmptyAnswer,        // the model returned no text
  kReplayMiss,         // replay mode and the request is not in the cache
};

inline constexpr EnumName<LlmErrorKind> kLlmErrorKindNames[] = {
    {LlmErrorKind::kUnreachable, "unreachable"},
    {LlmErrorKind::kTimeout, "timeout"},
    {LlmErrorKind::kAuth, "auth"},
    {LlmErrorKind::kRateLimited, "rate_limited"},
    {LlmErrorKind::kServer, "server"},
    {LlmErrorKind::kBadRequest, "bad_request"},
    {LlmErrorKind::kMalformedResponse, "malformed_response"},
    {LlmErrorKind::kTruncated, "truncated"},
    {LlmErrorKind::kEmptyAnswer, "empty_answer"},
    {LlmErrorKind::kReplayMiss, "replay_miss"}};
static_assert(IsCompleteTable(kLlmErrorKindNames));

// Stable lower-case name of a kind, e.g. "rate_limited" (used in results and logs).
const char* LlmErrorKindName(LlmErrorKind kind);
// Parses the names above; nullopt otherwise.
std::optional<LlmErrorKind> ParseLlmErrorKind(std::string_view name);

// True for the kinds where the same call may succeed later: unreachable, timeout, rate_limited,
// server.
bool IsTransient(LlmErrorKind kind);

// One failed HTTP attempt of a model call: retried when the call went on, or the last one.
struct LlmFault {
  int attempt = 0;  // 1 for the first attempt of the call
  LlmErrorKind kind = LlmErrorKind::kServer;
  int http_status = 0;   // 0 when no HTTP answer arrived (refused, dropped, timed out)
  std::string message;   // what the attempt got, without the API key, at most 200 bytes
  double wait_s = 0.0;   // the wait before the next attempt, s (0 after the last)
};
void to_json(nlohmann::json& j, const LlmFault& fault);
// Throws kecra::Error naming the field for a record that is not an LlmFault.
void from_json(const nlohmann::json& j, LlmFault& fault);

// A failed model call.
class LlmError : public Error {
 public:
  // `http_status` is 0 when no HTTP answer was received; `faults` are the call's failed HTTP
  // attempts, the last one included (empty when the call failed before or without HTTP).
  LlmError(LlmErrorKind kind, const std::string& message, int http_status = 0, std::vector<LlmFault> faults = {});

  LlmErrorKind kind() const { return kind_; }
  // The HTTP status of the last answer, 0 when there was none.
  int http_status() const { return http_status_; }
  // The failed attempts of the call, in order.
  const std::vector<LlmFault>& faults() const { return faults_; }

 private:
  LlmErrorKind kind_;
  int http_status_;
  std::vector<LlmFault> faults_;
};

// The SQLite record/replay cache could not be opened, read or written. A StorageError, so code
// that handles every store's failures alike catches it too.
class CacheError : public StorageError {
 public:
  using StorageError::StorageError;
};

}  // namespace kecra::llm
