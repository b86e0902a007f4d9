// The cache decorator in front of the OpenAI-compatible backend and a fake server.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "fake_openai_server.hpp"
#include "kecra/llm/llm_error.hpp"
#include "kecra/llm/openai_client.hpp"
#include "kecra/llm/response_cache.hpp"
#include "test_support.hpp"

namespace kecra::llm {
namespace {

using testing::CannedAnswer;
using testing::ChatAnswerBody;
using testing::FakeOpenAiServer;

constexpr const char* kSecretKey = "sk-SECRET-must-never-be-stored-42";

std::unique_ptr<ChatModel> Backend(const FakeOpenAiServer& server) {
  OpenAiConfig config;
  config.base_url = server.base_url();
  config.api_key = kSecretKey;
  config.total_timeout = std::chrono::milliseconds(300);
  config.retry.initial_backoff = std::chrono::milliseconds(5);
  config.retry.max_attempts = 2;
  return std::make_unique<OpenAiChatModel>(config);
}

ChatRequest Request(const std::string& text) {
  ChatRequest request;
  request.model = "gpt-4o";
  request.messages = {{Role::kSystem, "You are a planner."}, {Role::kUser, text}};
  request.temperature = 0.0;
  request.seed = 7;
  return request;
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(CachingOpenAiTest, ASecondIdenticalRequestIsServedFromTheCacheWithoutHttp) {
  FakeOpenAiServer server;
  server.Script({{200, ChatAnswerBody("plan A", "stop", 20, 4), {}, false}});
  const auto dir = testing::FreshTempDir();
  auto cache = ResponseCache::Open(dir / "cache.sqlite");
  CachingChatModel model(Backend(server), cache.get(), CacheMode::kReadWrite);

  const ChatResponse first = model.Complete(Request("stack red on purple"));
  const ChatResponse second = model.Complete(Request("stack red on purple"));
  EXPECT_EQ(server.request_count(), 1);
  EXPECT_FALSE(first.from_cache);
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(second.text, "plan A");
  EXPECT_EQ(second.finish_reason, "stop");
  EXPECT_EQ(second.usage.total_tokens, 24);
  EXPECT_EQ(second.attempts, 0);

  model.Complete(Request("stack blue on green"));  // a different request does go out
  EXPECT_EQ(server.request_count(), 2);
  const CacheStats stats = cache->Stats();
  EXPECT_EQ(stats.entries, 2);
  EXPECT_EQ(stats.hits, 1);
  EXPECT_EQ(stats.writes, 2);
}

TEST(CachingOpenAiTest, ErrorsAreNeverCached) {
  FakeOpenAiServer server;
  server.Script({{400, R"({"error":{"message":"bad"}})", {}, false},
                 {200, ChatAnswerBody("", "length"), {}, false},
                 {200, ChatAnswerBody("good"), {}, false}});
  const auto dir = testing::FreshTempDir();
  auto cache = ResponseCache::Open(dir / "cache.sqlite");
  CachingChatModel model(Backend(server), cache.get(), CacheMode::kReadWrite);
  EXPECT_THROW(model.Complete(Request("x")), LlmError);
  EXPECT_THROW(model.Complete(Request("x")), LlmError);  // truncated
  EXPECT_EQ(cache->Stats().entries, 0);
  EXPECT_EQ(model.Complete(Request("x")).text, "good");
  EXPECT_EQ(server.request_count(), 3);
  EXPECT_EQ(cache->Stats().entries, 1);
}

TEST(CachingOpenAiTest, TheApiKeyIsInNoKeyAndNoStoredRow) {
  FakeOpenAiServer server;
  server.Script({{200, ChatAnswerBody("fine"), {}, false}});
  const auto dir = testing::FreshTempDir();
  const auto path = dir / "cache.sqlite";
  {
    auto cache = ResponseCache::Open(path);
    CachingChatModel model(Backend(server), cache.get(), CacheMode::kReadWrite);
    model.Complete(Request("where is the red cube?"));
    int rows = 0;
    cache->ForEach([&rows](const CacheEntry& entry) {
      ++rows;
      EXPECT_EQ(entry.key.size(), 64u);
      for (const std::string* field :
           {&entry.key, &entry.endpoint, &entry.model, &entry.request, &entry.response}) {
        EXPECT_EQ(field->find(kSecretKey), std::string::npos) << *field;
        EXPECT_EQ(field->find("SECRET"), std::string::npos) << *field;
      }
      EXPECT_EQ(entry.request.find("127.0.0.1"), std::string::npos);  // nor the base URL
    });
    EXPECT_EQ(rows, 1);
  }
  // Nor anywhere in the database files.
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(ReadFile(entry.path()).find("SECRET"), std::string::npos) << entry.path();
  }
}

TEST(CachingOpenAiTest, ARecordedRunReplaysWithoutAServer) {
  const auto dir = testing::FreshTempDir();
  auto cache = ResponseCache::Open(dir / "cache.sqlite");
  {
    FakeOpenAiServer server;
    server.Script({{200, ChatAnswerBody("recorded answer"), {}, false}});
    CachingChatModel recorder(Backend(server), cache.get(), CacheMode::kReadWrite);
    recorder.Complete(Request("go"));
  }
  CachingChatModel replayer(nullptr, cache.get(), CacheMode::kReplay);
  const ChatResponse replayed = replayer.Complete(Request("go"));
  EXPECT_EQ(replayed.text, "recorded answer");
  EXPECT_TRUE(replayed.from_cache);
}

}  // namespace
}  // namespace kecra::llm
