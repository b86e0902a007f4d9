// Long-term memory with a server's embeddings (`--llm openai`) through the record/replay cache:
// episodes are embedded by the fake OpenAI-compatible server on loopback, retrieval finds them,
// and a replay of the same run answers from the cache with no server at all.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "../llm/fake_openai_server.hpp"
#include "kecra/harness/chat_backend.hpp"
#include "kecra/llm/llm_error.hpp"
#include "kecra/memory/episode_memory.hpp"

namespace kecra::memory {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// An embeddings answer of OpenAI's format with one vector per row of `vectors`.
std::string EmbeddingsBody(const std::vector<std::vector<double>>& vectors) {
  json data = json::array();
  for (std::size_t i = 0; i < vectors.size(); ++i) data.push_back({{"object", "embedding"}, {"index", i}, {"embedding", vectors[i]}});
  return json{{"object", "list"}, {"data", data}, {"model", "text-embedding-3-small"}, {"usage", {{"prompt_tokens", 7}, {"total_tokens", 7}}}}.dump();
}

agent::AgentState Corrected(const std::string& instruction, const std::string& correction) {
  agent::AgentState s;
  s.instruction = instruction;
  s.environments = {"Objects: red cube, blue cube."};
  vocab::SubTask pick;
  pick.object = "red cube";
  s.task_lists = {{pick}, {pick}};
  s.task_feedback = {correction};
  s.executions.resize(1);
  s.status = agent::EpisodeStatus::kApproved;
  return s;
}

TEST(OpenAiMemoryTest, ServerEmbeddingsAreRecordedAndAReplayRetrievesWithoutTheServer) {
  const fs::path cache = fs::temp_directory_path() / ("kecra_openai_memory_test_" + std::to_string(::getpid()) + ".db");
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(cache.string() + suffix);
  const std::string instruction = "put the red cube beside the blue cube";
  const std::string correction = "beside means on its right";
  const std::string query = "place the red cube beside the blue one";
  harness::LlmSettings settings;
  settings.backend = "openai";
  settings.cache_path = cache;
  std::vector<kg::Hit> recorded;
  {
    llm::testing::FakeOpenAiServer server;
    settings.base_url = server.base_url();
    // Storing embeds the instruction and the correction in one call; the query is the second call.
    server.Script({{200, EmbeddingsBody({{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}}), {}, false},
                   {200, EmbeddingsBody({{0.8, 0.6, 0.0}}), {}, false}});
    auto backend = harness::ChatBackend::Open(settings);
    auto memory = OpenMemory(MemorySettings{}, backend->embedder());
    memory->Store("t", Corrected(instruction, correction));
    const agent::Retrieved found = memory->PlanExamples(query, "");
    ASSERT_EQ(found.hits.size(), 1u);
    EXPECT_NEAR(found.hits.front().similarity, 0.8, 1e-6);
    EXPECT_EQ(found.hits.front().text, instruction);
    ASSERT_EQ(server.request_count(), 2);
    EXPECT_EQ(server.requests().front().path, "/v1/embeddings");
    EXPECT_EQ(json::parse(server.requests().front().body).at("input"), json({instruction, correction}));
    EXPECT_EQ(memory->graph().Stats().embedder_model, backend->embedder().ModelId());
    EXPECT_EQ(memory->graph().Stats().embedder_dimension, 3);
  }
  // No server now: replay answers the same embeddings from the cache.
  settings.base_url = "http://127.0.0.1:" + std::to_string(llm::testing::ClosedLoopbackPort()) + "/v1";
  settings.cache_mode = llm::CacheMode::kReplay;
  auto replay = harness::ChatBackend::Open(settings);
  auto memory = OpenMemory(MemorySettings{}, replay->embedder());
  memory->Store("t", Corrected(instruction, correction));
  const agent::Retrieved again = memory->PlanExamples(query, "");
  ASSERT_EQ(again.hits.size(), 1u);
  EXPECT_NEAR(again.hits.front().similarity, 0.8, 1e-6);
  // A text that was never embedded is an LLM error in replay, not a silent miss.
  EXPECT_THROW(memory->PlanExamples("stack the green cube on the purple cube", ""), llm::LlmError);
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(cache.string() + suffix);
}

}  // namespace
}  // namespace kecra::memory
