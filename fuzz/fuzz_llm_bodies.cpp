// libFuzzer target: what comes back from an OpenAI-compatible server or the record/replay cache,
// as any bytes: the chat-completions body, a stored response, stored embeddings. A malformed
// body is an LlmError naming what is wrong; nothing else may escape or crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "kecra/llm/llm_error.hpp"
#include "kecra/llm/openai_client.hpp"
#include "kecra/llm/request_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const nlohmann::json body = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (body.is_discarded()) return 0;
  kecra::llm::ChatRequest request;
  request.model = "fuzz-model";
  request.messages = {{kecra::llm::Role::kUser, "hello"}};
  try {
    (void)kecra::llm::ParseChatCompletion(body, request, "http://127.0.0.1:1/v1");
  } catch (const kecra::llm::LlmError&) {
  }
  try {
    (void)kecra::llm::ChatResponseFromJson(body);
  } catch (const kecra::llm::LlmError&) {
  }
  try {
    (void)kecra::llm::EmbeddingsFromJson(body);
  } catch (const kecra::llm::LlmError&) {
  }
  return 0;
}
