#include "kecra/llm/llm_error.hpp"

#include "kecra/core/text.hpp"

namespace kecra::llm {

const char* LlmErrorKindName(LlmErrorKind kind) { return NameOf(kLlmErrorKindNames, kind); }

std::optional<LlmErrorKind> ParseLlmErrorKind(std::string_view name) { return ValueOf(kLlmErrorKindNames, name); }

bool IsTransient(LlmErrorKind kind) {
  return kind == LlmErrorKind::kUnreachable || kind == LlmErrorKind::kTimeout ||
         kind == LlmErrorKind::kRateLimited || kind == LlmErrorKind::kServer;
}

void to_json(nlohmann::json& j, const LlmFault& fault) {
  j = {{"attempt", fault.attempt},
       {"kind", LlmErrorKindName(fault.kind)},
       {"http_status", fault.http_status},
       {"message", fault.message},
       {"wait_s", fault.wait_s}};
}

void from_json(const nlohmann::json& j, LlmFault& fault) {
  if (!j.is_object()) throw Error("an LLM fault record is not a JSON object: " + Abbreviated(j.dump(), 80));
  const std::string kind = j.at("kind").get<std::string>();
  const std::optional<LlmErrorKind> parsed = ParseLlmErrorKind(kind);
  if (!parsed) throw Error("an LLM fault record has kind '" + Abbreviated(kind, 40) + "'; expected " + NameList(kLlmErrorKindNames));
  fault.kind = *parsed;
  fault.attempt = j.at("attempt").get<int>();
  fault.http_status = j.at("http_status").get<int>();
  fault.message = j.at("message").get<std::string>();
  fault.wait_s = j.at("wait_s").get<double>();
}

LlmError::LlmError(LlmErrorKind kind, const std::string& message, int http_status, std::vector<LlmFault> faults)
    : Error(message), kind_(kind), http_status_(http_status), faults_(std::move(faults)) {}

}  // namespace kecra::llm
