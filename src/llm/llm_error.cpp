#include "kecra/llm/llm_error.hpp"

namespace kecra::llm {

const char* LlmErrorKindName(LlmErrorKind kind) {
  switch (kind) {
    case LlmErrorKind::kUnreachable: return "unreachable";
    case LlmErrorKind::kTimeout: return "timeout";
    case LlmErrorKind::kAuth: return "auth";
    case LlmErrorKind::kRateLimited: return "rate_limited";
    case LlmErrorKind::kServer: return "server";
    case LlmErrorKind::kBadRequest: return "bad_request";
    case LlmErrorKind::kMalformedResponse: return "malformed_response";
    case LlmErrorKind::kTruncated: return "truncated";
    case LlmErrorKind::kEmptyAnswer: return "empty_answer";
    case LlmErrorKind::kReplayMiss: return "replay_miss";
  }
  return "unknown";
}

bool IsTransient(LlmErrorKind kind) {
  return kind == LlmErrorKind::kUnreachable || kind == LlmErrorKind::kTimeout ||
         kind == LlmErrorKind::kRateLimited || kind == LlmErrorKind::kServer;
}

LlmError::LlmError(LlmErrorKind kind, const std::string& message, int http_status)
    : Error(message), kind_(kind), http_status_(http_status) {}

}  // namespace kecra::llm
