// `kecra llm ...` as a user runs it: the built binary, a fake server on 127.0.0.1.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

#include "fake_openai_server.hpp"
#include "test_support.hpp"

namespace kecra::llm {
namespace {

using testing::CannedAnswer;
using testing::ChatAnswerBody;
using testing::FakeOpenAiServer;

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr together
};

// Runs `<environment> kecra <arguments>` in a shell.
Result Kecra(const std::string& arguments, const std::string& environment = "") {
  const std::string command = environment + " '" + KECRA_BINARY + "' " + arguments + " 2>&1 </dev/null";
  Result result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) result.output.append(buffer.data(), n);
  const int raw = ::pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return result;
}

constexpr const char* kKeyEnv = "env -u OPENAI_BASE_URL OPENAI_API_KEY=sk-cli-SECRET-1";

TEST(LlmCliTest, EmbedPrintsTheCosineSimilarityAndTheSameVectorsEveryRun) {
  const std::string args = "llm embed --vectors 'move the red cube onto the purple cube' 'put the red block on the purple one'";
  const Result first = Kecra(args);
  const Result second = Kecra(args);
  EXPECT_EQ(first.status, 0) << first.output;
  EXPECT_NE(first.output.find("cosine similarity: 0."), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("offline-ngram-v1/512"), std::string::npos) << first.output;
  EXPECT_EQ(first.output, second.output);
}

TEST(LlmCliTest, ChatRecordsIntoTheCacheThenReplaysWithoutTheServer) {
  FakeOpenAiServer server;
  server.Script({{200, ChatAnswerBody("Pick the red cube with the right arm."), {}, false}});
  const auto cache = (testing::FreshTempDir() / "llm.sqlite").string();
  const std::string chat = "llm chat --base-url " + server.base_url() +
                           " --model fake --temperature 0 --seed 3 --max-tokens 64 --cache '" + cache + "' ";
  Result result = Kecra(chat + "'What first?'", kKeyEnv);
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("Pick the red cube with the right arm."), std::string::npos);
  EXPECT_EQ(server.request_count(), 1);

  result = Kecra(chat + "--cache-mode replay --usage 'What first?'", "env -u OPENAI_API_KEY");
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("Pick the red cube with the right arm."), std::string::npos);
  EXPECT_NE(result.output.find("from cache"), std::string::npos) << result.output;
  EXPECT_EQ(server.request_count(), 1);

  result = Kecra(chat + "--cache-mode replay 'Something never asked'", "env -u OPENAI_API_KEY");
  EXPECT_EQ(result.status, 1) << result.output;
  EXPECT_NE(result.output.find("replay mode: no recorded answer"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("Something never asked"), std::string::npos) << result.output;

  result = Kecra("llm cache stats --cache '" + cache + "'");
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("1 entries (1 chat, 0 embeddings)"), std::string::npos) << result.output;
  result = Kecra("llm cache export --cache '" + cache + "'");
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("\"endpoint\":\"chat/completions\""), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("SECRET"), std::string::npos) << result.output;
  result = Kecra("llm cache clear --cache '" + cache + "'");
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("removed 1 entries"), std::string::npos) << result.output;
}

TEST(LlmCliTest, BadInputIsExitTwoAndFailedCallsAreExitOne) {
  Result result = Kecra("llm chat --backend nonsense hi", kKeyEnv);
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("unknown chat backend 'nonsense'"), std::string::npos);

  result = Kecra("llm chat hi", "env -u OPENAI_API_KEY -u OPENAI_BASE_URL");
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("OPENAI_API_KEY"), std::string::npos) << result.output;

  result = Kecra("llm embed --backend nonsense a b");
  EXPECT_EQ(result.status, 2) << result.output;

  result = Kecra("llm cache stats --cache /nonexistent/llm.sqlite");
  EXPECT_EQ(result.status, 2) << result.output;

  const int port = testing::ClosedLoopbackPort();
  result = Kecra("llm chat --attempts 1 --timeout 0.3 --base-url http://127.0.0.1:" + std::to_string(port) + "/v1 hi",
                 kKeyEnv);
  EXPECT_EQ(result.status, 1) << result.output;
  EXPECT_NE(result.output.find("cannot reach the LLM server"), std::string::npos) << result.output;

  FakeOpenAiServer server;
  server.Script({{401, R"({"error":{"message":"Incorrect API key provided"}})", {}, false}});
  result = Kecra("llm chat --base-url " + server.base_url() + " hi", kKeyEnv);
  EXPECT_EQ(result.status, 1) << result.output;
  EXPECT_NE(result.output.find("refused the credentials (HTTP 401)"), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("SECRET"), std::string::npos) << result.output;
}

TEST(LlmCliTest, SubcommandsHaveHelp) {
  for (const char* command : {"llm chat", "llm embed", "llm cache export"}) {
    const Result result = Kecra(std::string(command) + " --help");
    EXPECT_EQ(result.status, 0) << command << ": " << result.output;
    EXPECT_NE(result.output.find("Usage:"), std::string::npos) << command;
  }
}

}  // namespace
}  // namespace kecra::llm
