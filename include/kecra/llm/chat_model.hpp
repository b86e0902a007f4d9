// The chat-model interface the agent sees: messages with roles in, text out, with token usage,
// latency and the finish reason. Backends (OpenAI-compatible HTTP, the cache decorator, the
// reference planner) implement ChatModel.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/llm/llm_error.hpp"

namespace kecra::llm {

// Author of a chat message, as in OpenAI's API.
enum class Role { kSystem, kUser, kAssistant };

// "system", "user" or "assistant".
const char* RoleName(Role role);
// Parses "system", "user" or "assistant"; throws InputError naming the text otherwise.
Role ParseRole(std::string_view name);

// One message of a conversation.
struct ChatMessage {
  Role role = Role::kUser;
  std::string content;
};
// A message as OpenAI's API writes it: {"role": .., "content": ..}.
void to_json(nlohmann::json& j, const ChatMessage& message);
// The inverse; throws InputError for an unknown role, nlohmann::json::exception for a missing field.
void from_json(const nlohmann::json& j, ChatMessage& message);

// The output format the model is asked for (OpenAI's `response_format`).
struct ResponseFormat {
  enum class Type { kText, kJsonObject, kJsonSchema };
  Type type = Type::kText;
  // kJsonSchema only: sent as {"type":"json_schema","json_schema":{"name":..,"schema":..,"strict":..}}.
  std::string schema_name;
  nlohmann::json schema;
  bool strict = true;

  // Plain text (the default; nothing is sent).
  static ResponseFormat Text() { return {}; }
  // {"type":"json_object"}: any JSON object.
  static ResponseFormat JsonObject();
  // {"type":"json_schema",...}: JSON that follows `schema` (a JSON Schema object).
  static ResponseFormat JsonSchema(std::string name, nlohmann::json schema, bool strict = true);
};

// One chat-completion request. Unset optionals are not sent, so the server's defaults apply.
struct ChatRequest {
  std::string model;  // e.g. "gpt-4o"; required
  std::vector<ChatMessage> messages;
  std::optional<double> temperature;  // 0..2
  std::optional<double> top_p;        // (0, 1]
  std::optional<std::int64_t> seed;   // best-effort determinism on servers that support it
  std::optional<int> max_tokens;      // upper bound on generated tokens, > 0
  std::vector<std::string> stop;      // stop sequences (at most 4 on OpenAI)
  ResponseFormat response_format;

  // Throws InputError naming the field when the request cannot be sent (no model, no messages,
  // a parameter out of range).
  void Validate() const;
};

// Tokens counted by the server (0 where it did not report them).
struct TokenUsage {
  std::int64_t prompt_tokens = 0;
  std::int64_t completion_tokens = 0;
  std::int64_t total_tokens = 0;
};

// The answer to a ChatRequest.
struct ChatResponse {
  std::string text;           // the assistant message's content
  std::string finish_reason;  // "stop", "length", "content_filter", ... as the server said
  std::string model;          // the model the server says answered (may be more specific)
  TokenUsage usage;
  double latency_s = 0.0;  // wall time of this call, s (a cache hit is fast)
  int attempts = 0;        // HTTP attempts made (0 for a cache hit)
  std::vector<LlmFault> faults;  // the attempts that failed before the answer came (retried)
  bool from_cache = false;
};

// A chat model. Implementations are safe to call from several threads at once.
class ChatModel {
 public:
  virtual ~ChatModel() = default;
  // Sends `request` and returns the answer. Throws InputError for an invalid request and LlmError
  // for every failure of the call (including a truncated or empty answer); never aborts.
  virtual ChatResponse Complete(const ChatRequest& request) = 0;
  // Short description of the backend for logs and results, e.g. "openai(http://127.0.0.1:8000/v1)".
  virtual std::string Describe() const = 0;
};

}  // namespace kecra::llm
