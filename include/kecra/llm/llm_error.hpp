// Errors of the LLM layer. Every failure of a model call is an LlmError with a closed kind, so that
// the agent can decide whether to retry or to count the episode as an LLM error; the message is
// written for a user (what failed, where, what the server said) and never contains the API key.
#pragma once

#include <string>
#include <string_view>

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

// Stable lower-case name of a kind, e.g. "rate_limited" (used in results and logs).
const char* LlmErrorKindName(LlmErrorKind kind);

// True for the kinds where the same call may succeed later: unreachable, timeout, rate_limited,
// server.
bool IsTransient(LlmErrorKind kind);

// A failed model call.
class LlmError : public Error {
 public:
  // `http_status` is 0 when no HTTP answer was received.
  LlmError(LlmErrorKind kind, const std::string& message, int http_status = 0);

  LlmErrorKind kind() const { return kind_; }
  // The HTTP status of the last answer, 0 when there was none.
  int http_status() const { return http_status_; }

 private:
  LlmErrorKind kind_;
  int http_status_;
};

// The SQLite record/replay cache could not be opened, read or written. A StorageError, so code
// that handles every store's failures alike catches it too.
class CacheError : public StorageError {
 public:
  using StorageError::StorageError;
};

}  // namespace kecra::llm
