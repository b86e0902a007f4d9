// The SQLite record/replay cache and the caching decorators, without HTTP.
#include "kecra/llm/response_cache.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "kecra/core/error.hpp"
#include "kecra/core/sqlite.hpp"
#include "kecra/llm/llm_error.hpp"
#include "kecra/llm/offline_embedder.hpp"
#include "test_support.hpp"

namespace kecra::llm {
namespace {

using testing::EchoChatModel;

ChatRequest Request(const std::string& text, const std::string& model = "gpt-4o") {
  ChatRequest request;
  request.model = model;
  request.messages = {{Role::kUser, text}};
  return request;
}

TEST(ResponseCacheTest, ReplayMissFailsWithAMessageThatNamesTheRequest) {
  const auto dir = testing::FreshTempDir();
  auto cache = ResponseCache::Open(dir / "cache.sqlite");
  CachingChatModel model(nullptr, cache.get(), CacheMode::kReplay);
  try {
    model.Complete(Request("Put the green cube to the left of the blue cube, please, carefully",
                           "llama3:8b"));
    FAIL() << "a replay miss must throw";
  } catch (const LlmError& e) {
    EXPECT_EQ(e.kind(), LlmErrorKind::kReplayMiss);
    const std::string message = e.what();
    EXPECT_NE(message.find("replay"), std::string::npos) << message;
    EXPECT_NE(message.find("llama3:8b"), std::string::npos) << message;
    EXPECT_NE(message.find("Put the green cube to the left"), std::string::npos) << message;
    EXPECT_NE(message.find("key "), std::string::npos) << message;
    EXPECT_NE(message.find((dir / "cache.sqlite").string()), std::string::npos) << message;
  }
}

TEST(ResponseCacheTest, ReadWriteRecordsAndReplayAnswersBitForBit) {
  const auto dir = testing::FreshTempDir();
  auto cache = ResponseCache::Open(dir / "cache.sqlite");
  std::atomic<int> calls{0};
  CachingChatModel recorder(std::make_unique<EchoChatModel>(&calls), cache.get(),
                            CacheMode::kReadWrite);
  const ChatResponse recorded = recorder.Complete(Request("hello"));
  EXPECT_EQ(recorder.Complete(Request("hello")).text, recorded.text);
  EXPECT_EQ(calls.load(), 1);

  CachingChatModel replayer(std::make_unique<EchoChatModel>(&calls), cache.get(), CacheMode::kReplay);
  const ChatResponse replayed = replayer.Complete(Request("hello"));
  EXPECT_EQ(replayed.text, recorded.text);
  EXPECT_EQ(replayed.usage.total_tokens, recorded.usage.total_tokens);
  EXPECT_EQ(calls.load(), 1);
  EXPECT_THROW(replayer.Complete(Request("hello again")), LlmError);
  EXPECT_EQ(calls.load(), 1);  // replay never calls the backend
}

TEST(ResponseCacheTest, OffModeNeitherReadsNorWrites) {
  const auto dir = testing::FreshTempDir();
  auto cache = ResponseCache::Open(dir / "cache.sqlite");
  std::atomic<int> calls{0};
  CachingChatModel model(std::make_unique<EchoChatModel>(&calls), cache.get(), CacheMode::kOff);
  model.Complete(Request("a"));
  model.Complete(Request("a"));
  EXPECT_EQ(calls.load(), 2);
  EXPECT_EQ(cache->Stats().entries, 0);
}

TEST(ResponseCacheTest, TheEntriesSurviveReopeningAndCanBeExportedAndCleared) {
  const auto dir = testing::FreshTempDir();
  std::atomic<int> calls{0};
  {
    auto cache = ResponseCache::Open(dir / "cache.sqlite");
    CachingChatModel model(std::make_unique<EchoChatModel>(&calls), cache.get(),
                           CacheMode::kReadWrite);
    model.Complete(Request("one"));
    model.Complete(Request("two"));
  }
  auto cache = ResponseCache::Open(dir / "cache.sqlite");
  const CacheStats stats = cache->Stats();
  EXPECT_EQ(stats.entries, 2);
  EXPECT_EQ(stats.chat_entries, 2);
  EXPECT_EQ(stats.embedding_entries, 0);
  EXPECT_GT(stats.stored_bytes, 0);
  std::vector<CacheEntry> entries;
  cache->ForEach([&entries](const CacheEntry& entry) { entries.push_back(entry); });
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].endpoint, "chat/completions");
  EXPECT_EQ(entries[0].model, "gpt-4o");
  EXPECT_NE(entries[0].request.find("\"one\""), std::string::npos);
  EXPECT_NE(entries[1].response.find("echo: two"), std::string::npos);
  EXPECT_FALSE(entries[0].created_at.empty());
  EXPECT_EQ(cache->Clear(), 2);
  EXPECT_EQ(cache->Stats().entries, 0);
}

TEST(ResponseCacheTest, TwoThreadsWritingAtOnceLoseNothing) {
  const auto dir = testing::FreshTempDir();
  auto cache = ResponseCache::Open(dir / "cache.sqlite");
  std::atomic<int> calls{0};
  CachingChatModel model(std::make_unique<EchoChatModel>(&calls), cache.get(), CacheMode::kReadWrite);
  constexpr int kPerThread = 150;
  auto work = [&model](int thread) {
    for (int i = 0; i < kPerThread; ++i) {
      model.Complete(Request("thread " + std::to_string(thread) + " call " + std::to_string(i)));
    }
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  EXPECT_EQ(cache->Stats().entries, 2 * kPerThread);
  EXPECT_EQ(calls.load(), 2 * kPerThread);
}

TEST(ResponseCacheTest, TwoConnectionsToOneFileWritingAtOnceLoseNothing) {
  // What two worker processes sharing a cache file do: separate connections, WAL, busy timeout.
  const auto dir = testing::FreshTempDir();
  const auto path = dir / "cache.sqlite";
  auto first = ResponseCache::Open(path);
  auto second = ResponseCache::Open(path);
  constexpr int kPerThread = 150;
  auto work = [](ResponseCache* cache, int thread) {
    for (int i = 0; i < kPerThread; ++i) {
      const std::string id = std::to_string(thread) + "/" + std::to_string(i);
      cache->Store({"key-" + id, "chat/completions", "m", "{\"id\":\"" + id + "\"}", "{}", ""});
    }
  };
  std::thread a(work, first.get(), 0), b(work, second.get(), 1);
  a.join();
  b.join();
  EXPECT_EQ(first->Stats().entries, 2 * kPerThread);
  std::set<std::string> keys;
  second->ForEach([&keys](const CacheEntry& entry) { keys.insert(entry.key); });
  EXPECT_EQ(keys.size(), static_cast<std::size_t>(2 * kPerThread));
}

TEST(ResponseCacheTest, AnExistingKeyKeepsItsFirstAnswer) {
  const auto dir = testing::FreshTempDir();
  auto cache = ResponseCache::Open(dir / "cache.sqlite");
  cache->Store({"k", "chat/completions", "m", "{}", "first", ""});
  cache->Store({"k", "chat/completions", "m", "{}", "second", ""});
  EXPECT_EQ(cache->Lookup("k").value(), "first");
  EXPECT_FALSE(cache->Lookup("other").has_value());
}

TEST(ResponseCacheTest, MergedCachesHoldEveryKeyOnceWithItsFirstAnswerAndTime) {
  const auto dir = testing::FreshTempDir();
  {
    auto a = ResponseCache::Open(dir / "shard1.sqlite");
    a->Store({"k1", "chat/completions", "m", "{}", "one", "2026-01-02T03:04:05.000Z"});
    a->Store({"k2", "embeddings", "e", "{}", "two", ""});
    auto b = ResponseCache::Open(dir / "shard2.sqlite");
    b->Store({"k2", "embeddings", "e", "{}", "two", ""});               // the same answer twice
    b->Store({"k1", "chat/completions", "m", "{}", "other", ""});       // another answer: the first is kept
    b->Store({"k3", "chat/completions", "m", "{}", "three", ""});
  }
  const CacheMergeSummary s = MergeCaches({dir / "shard1.sqlite", dir / "shard2.sqlite"}, dir / "all.sqlite");
  EXPECT_EQ(s.read, 5);
  EXPECT_EQ(s.added, 3);
  EXPECT_EQ(s.differing, 1);
  auto merged = ResponseCache::Open(dir / "all.sqlite");
  EXPECT_EQ(merged->Lookup("k1").value(), "one");
  EXPECT_EQ(merged->Lookup("k3").value(), "three");
  std::string created;
  merged->ForEach([&created](const CacheEntry& e) {
    if (e.key == "k1") created = e.created_at;
  });
  EXPECT_EQ(created, "2026-01-02T03:04:05.000Z");
  // Again into the same output: nothing new.
  EXPECT_EQ(MergeCaches({dir / "shard2.sqlite"}, dir / "all.sqlite").added, 0);
  EXPECT_THROW(MergeCaches({dir / "missing.sqlite"}, dir / "x.sqlite"), InputError);
  EXPECT_THROW(MergeCaches({dir / "all.sqlite"}, dir / "all.sqlite"), InputError);
  EXPECT_THROW(MergeCaches({}, dir / "x.sqlite"), InputError);
}

TEST(ResponseCacheTest, CachingEmbedderServesTheSameVectorsFromTheCache) {
  const auto dir = testing::FreshTempDir();
  auto cache = ResponseCache::Open(dir / "cache.sqlite");
  CachingEmbedder embedder(std::make_unique<OfflineEmbedder>(), cache.get(), CacheMode::kReadWrite);
  const Embeddings first = embedder.Embed({"red cube", "left arm"});
  const Embeddings second = embedder.Embed({"red cube", "left arm"});
  EXPECT_FALSE(first.from_cache);
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(first.vectors, second.vectors);  // exact float equality
  EXPECT_EQ(cache->Stats().embedding_entries, 1);
  CachingEmbedder replayer(std::make_unique<OfflineEmbedder>(), cache.get(), CacheMode::kReplay);
  EXPECT_EQ(replayer.Embed({"red cube", "left arm"}).vectors, first.vectors);
  EXPECT_THROW(replayer.Embed({"blue cube"}), LlmError);
}

TEST(ResponseCacheTest, ModesParseAndBadValuesAreInputErrors) {
  EXPECT_EQ(ParseCacheMode("off"), CacheMode::kOff);
  EXPECT_EQ(ParseCacheMode("read-write"), CacheMode::kReadWrite);
  EXPECT_EQ(ParseCacheMode("replay"), CacheMode::kReplay);
  EXPECT_THROW(ParseCacheMode("sometimes"), InputError);
  EXPECT_STREQ(CacheModeName(CacheMode::kReadWrite), "read-write");
  EXPECT_THROW(CachingChatModel(nullptr, nullptr, CacheMode::kReadWrite), InputError);
}

TEST(ResponseCacheTest, AFileThatIsNotADatabaseIsACacheError) {
  const auto dir = testing::FreshTempDir();
  EXPECT_THROW(ResponseCache::Open(dir / "missing-folder" / "cache.sqlite"), CacheError);
  {
    std::FILE* file = std::fopen((dir / "junk.sqlite").string().c_str(), "wb");
    std::fputs("this is not an SQLite database, just some text that is long enough to matter", file);
    std::fclose(file);
  }
  EXPECT_THROW(ResponseCache::Open(dir / "junk.sqlite"), CacheError);
}

TEST(ResponseCacheTest, AFileOfANewerSchemaIsACacheErrorThatSaysSo) {
  const auto dir = testing::FreshTempDir();
  const auto path = dir / "cache.sqlite";
  ResponseCache::Open(path)->Store({"k", "chat/completions", "m", "{}", "first", ""});
  EXPECT_EQ(ResponseCache::Open(path)->Lookup("k").value(), "first");  // a version-1 file reopens
  {
    sqlite::Database db(path, "test");
    EXPECT_EQ(db.Meta("llm_cache_meta", "schema_version"), "1");
    db.SetMeta("llm_cache_meta", "schema_version", "2");  // as a newer build would
  }
  try {
    ResponseCache::Open(path);
    FAIL() << "a newer schema must be refused";
  } catch (const CacheError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("LLM cache " + path.string()), std::string::npos) << message;
    EXPECT_NE(message.find("schema version 2"), std::string::npos) << message;
    EXPECT_NE(message.find("newer"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace kecra::llm
