// Canonical requests and cache keys.
#include "kecra/llm/request_json.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <set>
#include <string>

namespace kecra::llm {
namespace {

ChatRequest BaseRequest() {
  ChatRequest request;
  request.model = "gpt-4o";
  request.messages = {{Role::kSystem, "You plan."}, {Role::kUser, "Move the red cube."}};
  request.temperature = 0.0;
  request.top_p = 1.0;
  request.seed = 42;
  request.max_tokens = 512;
  request.response_format = ResponseFormat::JsonObject();
  return request;
}

TEST(CacheKeyTest, TheSameRequestAlwaysGivesTheSameKey) {
  const std::string key = CacheKey(CanonicalChatRequest(BaseRequest()));
  EXPECT_EQ(key.size(), 64u);
  EXPECT_EQ(key, CacheKey(CanonicalChatRequest(BaseRequest())));
  EXPECT_EQ(key.find_first_not_of("0123456789abcdef"), std::string::npos);
}

TEST(CacheKeyTest, ChangingAnyFieldThatMattersChangesTheKey) {
  const std::map<std::string, std::function<void(ChatRequest&)>> changes = {
      {"model", [](ChatRequest& r) { r.model = "gpt-4o-mini"; }},
      {"content", [](ChatRequest& r) { r.messages[1].content = "Move the blue cube."; }},
      {"role", [](ChatRequest& r) { r.messages[0].role = Role::kUser; }},
      {"extra message", [](ChatRequest& r) { r.messages.push_back({Role::kAssistant, "ok"}); }},
      {"message order", [](ChatRequest& r) { std::swap(r.messages[0], r.messages[1]); }},
      {"temperature", [](ChatRequest& r) { r.temperature = 0.7; }},
      {"no temperature", [](ChatRequest& r) { r.temperature.reset(); }},
      {"top_p", [](ChatRequest& r) { r.top_p = 0.5; }},
      {"seed", [](ChatRequest& r) { r.seed = 43; }},
      {"max_tokens", [](ChatRequest& r) { r.max_tokens = 256; }},
      {"stop", [](ChatRequest& r) { r.stop = {"\n\n"}; }},
      {"text format", [](ChatRequest& r) { r.response_format = ResponseFormat::Text(); }},
      {"schema format",
       [](ChatRequest& r) {
         r.response_format = ResponseFormat::JsonSchema("poses", {{"type", "object"}});
       }},
      {"schema strictness",
       [](ChatRequest& r) {
         r.response_format = ResponseFormat::JsonSchema("poses", {{"type", "object"}}, false);
       }},
      {"schema body",
       [](ChatRequest& r) {
         r.response_format = ResponseFormat::JsonSchema("poses", {{"type", "array"}});
       }},
  };
  std::set<std::string> keys = {CacheKey(CanonicalChatRequest(BaseRequest()))};
  for (const auto& [name, change] : changes) {
    ChatRequest request = BaseRequest();
    change(request);
    EXPECT_TRUE(keys.insert(CacheKey(CanonicalChatRequest(request))).second)
        << "changing " << name << " did not change the key";
  }
}

TEST(CacheKeyTest, TheCanonicalFormHasTheSchemaVersionAndEndpointAndNothingElse) {
  const nlohmann::json canonical = CanonicalChatRequest(BaseRequest());
  EXPECT_EQ(canonical.at("cache_schema"), kCacheSchemaVersion);
  EXPECT_EQ(canonical.at("endpoint"), "chat/completions");
  EXPECT_EQ(canonical.size(), 3u);
  EXPECT_EQ(canonical.at("request"), ChatRequestBody(BaseRequest()));
  // Embeddings: model id and texts, order matters.
  const std::string a = CacheKey(CanonicalEmbeddingRequest("m", {"x", "y"}));
  EXPECT_NE(a, CacheKey(CanonicalEmbeddingRequest("m", {"y", "x"})));
  EXPECT_NE(a, CacheKey(CanonicalEmbeddingRequest("m2", {"x", "y"})));
  EXPECT_NE(a, CacheKey(CanonicalChatRequest(BaseRequest())));
}

TEST(CacheKeyTest, StoredAnswersRoundTrip) {
  ChatResponse response;
  response.text = "[1, 2]";
  response.finish_reason = "stop";
  response.model = "gpt-4o-2024-08-06";
  response.usage = {10, 4, 14};
  response.latency_s = 0.25;
  response.attempts = 2;
  const ChatResponse back = ChatResponseFromJson(nlohmann::json::parse(ChatResponseToJson(response).dump()));
  EXPECT_EQ(back.text, response.text);
  EXPECT_EQ(back.model, response.model);
  EXPECT_EQ(back.usage.total_tokens, 14);
  Embeddings embeddings;
  embeddings.vectors = {{0.1f, -0.2f, 1.0f / 3.0f}, {0.70710677f, 0.70710677f, 0.0f}};
  const Embeddings vectors_back = EmbeddingsFromJson(nlohmann::json::parse(EmbeddingsToJson(embeddings).dump()));
  EXPECT_EQ(vectors_back.vectors, embeddings.vectors);  // bit for bit
}

}  // namespace
}  // namespace kecra::llm
