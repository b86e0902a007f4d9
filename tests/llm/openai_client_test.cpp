// The OpenAI-compatible backend against a fake server on 127.0.0.1.
#include "kecra/llm/openai_client.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include <nlohmann/json.hpp>

#include "fake_openai_server.hpp"
#include "http_json_client.hpp"
#include "kecra/core/error.hpp"
#include "kecra/llm/llm_error.hpp"

namespace kecra::llm {
namespace {

using testing::CannedAnswer;
using testing::ChatAnswerBody;
using testing::FakeOpenAiServer;
using json = nlohmann::json;

constexpr const char* kTestKey = "sk-test-0123456789abcdef";

// A configuration for the fake server: short timeouts and back-offs so that the tests are fast.
OpenAiConfig FastConfig(const std::string& base_url) {
  OpenAiConfig config;
  config.base_url = base_url;
  config.api_key = kTestKey;
  config.connect_timeout = std::chrono::milliseconds(300);
  config.total_timeout = std::chrono::milliseconds(300);
  config.retry.max_attempts = 3;
  config.retry.initial_backoff = std::chrono::milliseconds(10);
  config.retry.max_backoff = std::chrono::milliseconds(40);
  config.retry.max_retry_after = std::chrono::milliseconds(2000);
  return config;
}

ChatRequest SimpleRequest() {
  ChatRequest request;
  request.model = "fake-model";
  request.messages = {{Role::kUser, "Say ok."}};
  return request;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Runs `call`, expects an LlmError, and returns it.
template <typename Call>
LlmError ExpectLlmError(Call call) {
  try {
    call();
  } catch (const LlmError& e) {
    return e;
  }
  ADD_FAILURE() << "no LlmError thrown";
  return LlmError(LlmErrorKind::kServer, "none");
}

TEST(OpenAiChatModelTest, SendsEveryFieldAndReadsTheAnswer) {
  FakeOpenAiServer server;
  server.Script({{200, ChatAnswerBody("[\"pick red cube\"]", "stop", 42, 7), {}, false}});
  OpenAiChatModel model(FastConfig(server.base_url()));

  ChatRequest request;
  request.model = "gpt-4o";
  request.messages = {{Role::kSystem, "You plan robot tasks."},
                      {Role::kUser, "Move the red cube onto the purple cube."},
                      {Role::kAssistant, "Which arm?"},
                      {Role::kUser, "The right one."}};
  request.temperature = 0.2;
  request.top_p = 0.9;
  request.seed = 1234;
  request.max_tokens = 256;
  request.stop = {"END"};
  request.response_format = ResponseFormat::JsonSchema(
      "task_list", json{{"type", "object"}, {"properties", {{"tasks", {{"type", "array"}}}}}});
  const ChatResponse response = model.Complete(request);

  EXPECT_EQ(response.text, "[\"pick red cube\"]");
  EXPECT_EQ(response.finish_reason, "stop");
  EXPECT_EQ(response.model, "fake-model-2024");
  EXPECT_EQ(response.usage.prompt_tokens, 42);
  EXPECT_EQ(response.usage.completion_tokens, 7);
  EXPECT_EQ(response.usage.total_tokens, 49);
  EXPECT_EQ(response.attempts, 1);
  EXPECT_FALSE(response.from_cache);
  EXPECT_GT(response.latency_s, 0.0);

  ASSERT_EQ(server.request_count(), 1);
  const testing::ReceivedRequest sent = server.requests()[0];
  EXPECT_EQ(sent.path, "/v1/chat/completions");
  EXPECT_EQ(sent.headers.at("authorization"), std::string("Bearer ") + kTestKey);
  EXPECT_EQ(sent.headers.at("content-type"), "application/json");
  const json body = json::parse(sent.body);
  EXPECT_EQ(body.at("model"), "gpt-4o");
  ASSERT_EQ(body.at("messages").size(), 4u);
  EXPECT_EQ(body["messages"][0], (json{{"role", "system"}, {"content", "You plan robot tasks."}}));
  EXPECT_EQ(body["messages"][1]["role"], "user");
  EXPECT_EQ(body["messages"][1]["content"], "Move the red cube onto the purple cube.");
  EXPECT_EQ(body["messages"][2]["role"], "assistant");
  EXPECT_EQ(body["messages"][3]["content"], "The right one.");
  EXPECT_DOUBLE_EQ(body.at("temperature").get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(body.at("top_p").get<double>(), 0.9);
  EXPECT_EQ(body.at("seed"), 1234);
  EXPECT_EQ(body.at("max_tokens"), 256);
  EXPECT_EQ(body.at("stop"), json::array({"END"}));
  const json& format = body.at("response_format");
  EXPECT_EQ(format.at("type"), "json_schema");
  EXPECT_EQ(format.at("json_schema").at("name"), "task_list");
  EXPECT_EQ(format.at("json_schema").at("strict"), true);
  EXPECT_EQ(format.at("json_schema").at("schema").at("type"), "object");
  EXPECT_FALSE(body.contains("stream"));
}

TEST(OpenAiChatModelTest, UnsetOptionsAreNotSentAndJsonObjectFormatIs) {
  FakeOpenAiServer server;
  OpenAiConfig config = FastConfig(server.base_url() + "/");  // a trailing slash is fine
  config.api_key.clear();  // a local server needs no key: no Authorization header
  OpenAiChatModel model(config);
  ChatRequest request = SimpleRequest();
  request.response_format = ResponseFormat::JsonObject();
  model.Complete(request);
  const testing::ReceivedRequest sent = server.requests().at(0);
  EXPECT_EQ(sent.path, "/v1/chat/completions");
  EXPECT_EQ(sent.headers.count("authorization"), 0u);
  const json body = json::parse(sent.body);
  EXPECT_EQ(body.at("response_format"), (json{{"type", "json_object"}}));
  for (const char* field : {"temperature", "top_p", "seed", "max_tokens", "stop"}) {
    EXPECT_FALSE(body.contains(field)) << field;
  }
}

TEST(OpenAiChatModelTest, RetryAfterOneSecondThenSuccessWaitsAboutOneSecondAndRetriesOnce) {
  FakeOpenAiServer server;
  server.Script({{429, R"({"error":{"message":"Rate limit reached"}})", {{"Retry-After", "1"}}, false},
                 {200, ChatAnswerBody("ok"), {}, false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  const auto start = std::chrono::steady_clock::now();
  const ChatResponse response = model.Complete(SimpleRequest());
  const double elapsed = SecondsSince(start);
  EXPECT_EQ(response.text, "ok");
  EXPECT_EQ(response.attempts, 2);
  EXPECT_EQ(server.request_count(), 2);
  EXPECT_GE(elapsed, 0.95);
  EXPECT_LT(elapsed, 1.8);
}

TEST(OpenAiChatModelTest, RetryAfterMsIsPreferredToRetryAfter) {
  FakeOpenAiServer server;
  server.Script({{429, "{}", {{"retry-after-ms", "30"}, {"Retry-After", "1"}}, false},
                 {200, ChatAnswerBody("ok"), {}, false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(model.Complete(SimpleRequest()).text, "ok");
  EXPECT_LT(SecondsSince(start), 0.5);
  EXPECT_EQ(server.request_count(), 2);
}

TEST(OpenAiChatModelTest, TwoServerErrorsThenSuccess) {
  FakeOpenAiServer server;
  server.Script({{500, R"({"error":{"message":"boom"}})", {}, false},
                 {500, R"({"error":{"message":"boom"}})", {}, false},
                 {200, ChatAnswerBody("third time"), {}, false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  const ChatResponse response = model.Complete(SimpleRequest());
  EXPECT_EQ(response.text, "third time");
  EXPECT_EQ(response.attempts, 3);
  EXPECT_EQ(server.request_count(), 3);
}

TEST(OpenAiChatModelTest, ServerErrorsPastTheRetryBudgetAreAServerError) {
  FakeOpenAiServer server;
  server.Script({{503, R"({"error":{"message":"overloaded"}})", {}, false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  const LlmError error = ExpectLlmError([&] { model.Complete(SimpleRequest()); });
  EXPECT_EQ(error.kind(), LlmErrorKind::kServer);
  EXPECT_EQ(error.http_status(), 503);
  EXPECT_NE(std::string(error.what()).find("overloaded"), std::string::npos) << error.what();
  EXPECT_NE(std::string(error.what()).find("3 attempts"), std::string::npos) << error.what();
  EXPECT_EQ(server.request_count(), 3);
}

TEST(OpenAiChatModelTest, RateLimitPastTheRetryBudgetIsRateLimited) {
  FakeOpenAiServer server;
  server.Script({{429, R"({"error":{"message":"slow down"}})", {{"retry-after-ms", "5"}}, false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  const LlmError error = ExpectLlmError([&] { model.Complete(SimpleRequest()); });
  EXPECT_EQ(error.kind(), LlmErrorKind::kRateLimited);
  EXPECT_EQ(server.request_count(), 3);
}

TEST(OpenAiChatModelTest, BadRequestFailsAtOnceWithTheServersMessage) {
  FakeOpenAiServer server;
  server.Script({{400,
                  R"({"error":{"message":"Unknown parameter: 'foo'.","type":"invalid_request_error"}})",
                  {},
                  false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  const LlmError error = ExpectLlmError([&] { model.Complete(SimpleRequest()); });
  EXPECT_EQ(error.kind(), LlmErrorKind::kBadRequest);
  EXPECT_EQ(error.http_status(), 400);
  EXPECT_NE(std::string(error.what()).find("Unknown parameter: 'foo'."), std::string::npos)
      << error.what();
  EXPECT_EQ(server.request_count(), 1);
}

TEST(OpenAiChatModelTest, PlainStringErrorBodiesOfLocalServersAreShown) {
  FakeOpenAiServer server;
  server.Script({{404, R"({"error":"model 'llama9' not found"})", {}, false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  const LlmError error = ExpectLlmError([&] { model.Complete(SimpleRequest()); });
  EXPECT_EQ(error.kind(), LlmErrorKind::kBadRequest);
  EXPECT_NE(std::string(error.what()).find("model 'llama9' not found"), std::string::npos);
  EXPECT_EQ(server.request_count(), 1);
}

TEST(OpenAiChatModelTest, WrongKeyIsAnAuthErrorAndTheKeyIsNotInTheMessage) {
  FakeOpenAiServer server;
  server.Script({{401,
                  std::string(R"({"error":{"message":"Incorrect API key provided: )") + kTestKey +
                      R"(."}})",
                  {},
                  false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  const LlmError error = ExpectLlmError([&] { model.Complete(SimpleRequest()); });
  EXPECT_EQ(error.kind(), LlmErrorKind::kAuth);
  EXPECT_EQ(error.http_status(), 401);
  const std::string message = error.what();
  EXPECT_NE(message.find("Incorrect API key provided"), std::string::npos) << message;
  EXPECT_NE(message.find("OPENAI_API_KEY"), std::string::npos) << message;
  EXPECT_EQ(message.find(kTestKey), std::string::npos) << message;
  EXPECT_EQ(server.request_count(), 1);
}

TEST(OpenAiChatModelTest, ASilentServerHitsTheTimeout) {
  FakeOpenAiServer server;
  server.Script({{200, ChatAnswerBody("too late"), {}, true}});
  OpenAiConfig config = FastConfig(server.base_url());
  config.retry.max_attempts = 1;
  OpenAiChatModel model(config);
  const auto start = std::chrono::steady_clock::now();
  const LlmError error = ExpectLlmError([&] { model.Complete(SimpleRequest()); });
  EXPECT_EQ(error.kind(), LlmErrorKind::kTimeout);
  EXPECT_LT(SecondsSince(start), 1.5);
  EXPECT_NE(std::string(error.what()).find("300 ms"), std::string::npos) << error.what();
}

TEST(OpenAiChatModelTest, MalformedJsonIsAClearError) {
  FakeOpenAiServer server;
  server.Script({{200, "{\"choices\": [ {\"message\": ", {}, false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  const LlmError error = ExpectLlmError([&] { model.Complete(SimpleRequest()); });
  EXPECT_EQ(error.kind(), LlmErrorKind::kMalformedResponse);
  EXPECT_NE(std::string(error.what()).find("not a JSON object"), std::string::npos) << error.what();
  EXPECT_EQ(server.request_count(), 3);  // bytes garbled on the way: sent again, as for a 5xx
  ASSERT_EQ(error.faults().size(), 3u);
  for (const LlmFault& fault : error.faults()) EXPECT_EQ(fault.kind, LlmErrorKind::kMalformedResponse);
}

TEST(OpenAiChatModelTest, RetriedFaultsAreRecordedWithTheAnswer) {
  FakeOpenAiServer server;
  server.Script({{503, R"({"error":{"message":"overloaded"}})", {}, false},
                 {429, R"({"error":{"message":"slow down"}})", {{"retry-after-ms", "5"}}, false},
                 {200, "<html>proxy</html>", {}, false},
                 {200, ChatAnswerBody("fourth time"), {}, false}});
  OpenAiConfig config = FastConfig(server.base_url());
  config.retry.max_attempts = 4;
  OpenAiChatModel model(config);
  const ChatResponse response = model.Complete(SimpleRequest());
  EXPECT_EQ(response.text, "fourth time");
  EXPECT_EQ(response.attempts, 4);
  ASSERT_EQ(response.faults.size(), 3u);
  EXPECT_EQ(response.faults[0].kind, LlmErrorKind::kServer);
  EXPECT_EQ(response.faults[0].http_status, 503);
  EXPECT_EQ(response.faults[0].attempt, 1);
  EXPECT_NE(response.faults[0].message.find("overloaded"), std::string::npos) << response.faults[0].message;
  EXPECT_GT(response.faults[0].wait_s, 0.0);
  EXPECT_EQ(response.faults[1].kind, LlmErrorKind::kRateLimited);
  EXPECT_DOUBLE_EQ(response.faults[1].wait_s, 0.005);  // the server's retry-after-ms
  EXPECT_EQ(response.faults[2].kind, LlmErrorKind::kMalformedResponse);
  EXPECT_EQ(response.faults[2].attempt, 3);
  // A fault record reads back as it was written.
  const LlmFault copy = json(response.faults[1]).get<LlmFault>();
  EXPECT_EQ(json(copy), json(response.faults[1]));
  EXPECT_THROW(json({{"attempt", 1}, {"kind", "bogus"}, {"http_status", 0}, {"message", ""}, {"wait_s", 0}}).get<LlmFault>(), Error);
}

TEST(OpenAiChatModelTest, ACallThatFailsForGoodCarriesEveryFault) {
  FakeOpenAiServer server;
  server.Script({{500, R"({"error":{"message":"boom"}})", {}, false},
                 {200, R"({"no_choices": true})", {}, false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  const LlmError error = ExpectLlmError([&] { model.Complete(SimpleRequest()); });
  EXPECT_EQ(error.kind(), LlmErrorKind::kMalformedResponse);  // a JSON object that is no answer: not sent again
  ASSERT_EQ(error.faults().size(), 2u);
  EXPECT_EQ(error.faults()[0].kind, LlmErrorKind::kServer);
  EXPECT_EQ(error.faults()[1].kind, LlmErrorKind::kMalformedResponse);
  EXPECT_EQ(error.faults()[1].attempt, 2);
  EXPECT_EQ(server.request_count(), 2);
}

TEST(OpenAiChatModelTest, JsonWithoutChoicesIsMalformed) {
  FakeOpenAiServer server;
  server.Script({{200, R"({"object":"chat.completion","choices":[]})", {}, false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  const LlmError error = ExpectLlmError([&] { model.Complete(SimpleRequest()); });
  EXPECT_EQ(error.kind(), LlmErrorKind::kMalformedResponse);
  EXPECT_NE(std::string(error.what()).find("choices"), std::string::npos) << error.what();
}

TEST(OpenAiChatModelTest, FinishReasonLengthIsTruncated) {
  FakeOpenAiServer server;
  server.Script({{200, ChatAnswerBody("[{\"x\": 0.5, \"y\":", "length", 30, 16), {}, false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  ChatRequest request = SimpleRequest();
  request.max_tokens = 16;
  const LlmError error = ExpectLlmError([&] { model.Complete(request); });
  EXPECT_EQ(error.kind(), LlmErrorKind::kTruncated);
  EXPECT_NE(std::string(error.what()).find("max_tokens 16"), std::string::npos) << error.what();
}

TEST(OpenAiChatModelTest, EmptyOrNullContentIsAnEmptyAnswer) {
  FakeOpenAiServer server;
  server.Script({{200, ChatAnswerBody("  \n"), {}, false},
                 {200,
                  R"({"choices":[{"message":{"role":"assistant","content":null},"finish_reason":"stop"}]})",
                  {},
                  false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  EXPECT_EQ(ExpectLlmError([&] { model.Complete(SimpleRequest()); }).kind(),
            LlmErrorKind::kEmptyAnswer);
  EXPECT_EQ(ExpectLlmError([&] { model.Complete(SimpleRequest()); }).kind(),
            LlmErrorKind::kEmptyAnswer);
}

TEST(OpenAiChatModelTest, AnUnreachablePortIsUnreachable) {
  OpenAiConfig config = FastConfig("http://127.0.0.1:" + std::to_string(testing::ClosedLoopbackPort()) + "/v1");
  config.retry.max_attempts = 2;
  OpenAiChatModel model(config);
  const LlmError error = ExpectLlmError([&] { model.Complete(SimpleRequest()); });
  EXPECT_EQ(error.kind(), LlmErrorKind::kUnreachable);
  EXPECT_EQ(error.http_status(), 0);
  EXPECT_NE(std::string(error.what()).find("cannot reach the LLM server at http://127.0.0.1:"),
            std::string::npos)
      << error.what();
}

TEST(OpenAiChatModelTest, OpenAisApiWithoutAKeyFailsBeforeAnyNetworkCall) {
  OpenAiConfig config;
  config.api_key.clear();
  EXPECT_TRUE(config.IsOpenAiApi());
  EXPECT_THROW(config.RequireKey(), InputError);
  OpenAiChatModel model(config);
  EXPECT_EQ(ExpectLlmError([&] { model.Complete(SimpleRequest()); }).kind(), LlmErrorKind::kAuth);
}

TEST(OpenAiChatModelTest, InvalidRequestsAndConfigurationsAreInputErrors) {
  OpenAiConfig config;
  config.base_url = "ftp://example";
  EXPECT_THROW(OpenAiChatModel{config}, InputError);
  config = FastConfig("http://127.0.0.1:9/v1");
  config.retry.jitter = 1.5;
  EXPECT_THROW(OpenAiChatModel{config}, InputError);
  OpenAiChatModel model(FastConfig("http://127.0.0.1:9/v1"));
  ChatRequest request = SimpleRequest();
  request.temperature = 3.0;
  EXPECT_THROW(model.Complete(request), InputError);
  request = SimpleRequest();
  request.messages.clear();
  EXPECT_THROW(model.Complete(request), InputError);
}

TEST(OpenAiConfigTest, EnvironmentProvidesBaseUrlAndKey) {
  ::setenv("OPENAI_BASE_URL", "http://127.0.0.1:8000/v1", 1);
  ::setenv("OPENAI_API_KEY", "sk-from-env", 1);
  const OpenAiConfig config = OpenAiConfig::FromEnvironment();
  ::unsetenv("OPENAI_BASE_URL");
  ::unsetenv("OPENAI_API_KEY");
  EXPECT_EQ(config.base_url, "http://127.0.0.1:8000/v1");
  EXPECT_EQ(config.api_key, "sk-from-env");
  EXPECT_FALSE(config.IsOpenAiApi());
  EXPECT_EQ(OpenAiConfig::FromEnvironment().base_url, kOpenAiDefaultBaseUrl);
}

TEST(OpenAiEmbedderTest, SeveralInputsComeBackInInputOrderEvenWhenListedOutOfOrder) {
  FakeOpenAiServer server;
  const json answer = {
      {"object", "list"},
      {"model", "text-embedding-3-small"},
      {"data",
       {{{"object", "embedding"}, {"index", 2}, {"embedding", {0.0, 0.0, 2.0}}},
        {{"object", "embedding"}, {"index", 0}, {"embedding", {3.0, 4.0, 0.0}}},
        {{"object", "embedding"}, {"index", 1}, {"embedding", {0.0, 1.0, 0.0}}}}},
      {"usage", {{"prompt_tokens", 9}, {"total_tokens", 9}}}};
  server.Script({{200, answer.dump(), {}, false}});
  OpenAiConfig config = FastConfig(server.base_url());
  config.embedding_dimensions = 3;
  OpenAiEmbedder embedder(config);
  EXPECT_EQ(embedder.ModelId(), "text-embedding-3-small/3");
  const Embeddings result = embedder.Embed({"red cube", "blue cube", "left arm"});

  ASSERT_EQ(result.vectors.size(), 3u);
  EXPECT_FLOAT_EQ(result.vectors[0][0], 0.6f);  // normalised on arrival
  EXPECT_FLOAT_EQ(result.vectors[0][1], 0.8f);
  EXPECT_FLOAT_EQ(result.vectors[1][1], 1.0f);
  EXPECT_FLOAT_EQ(result.vectors[2][2], 1.0f);
  EXPECT_EQ(result.usage.prompt_tokens, 9);
  EXPECT_EQ(embedder.Dimension(), 3);

  ASSERT_EQ(server.request_count(), 1);
  const testing::ReceivedRequest sent = server.requests()[0];
  EXPECT_EQ(sent.path, "/v1/embeddings");
  const json body = json::parse(sent.body);
  EXPECT_EQ(body.at("model"), "text-embedding-3-small");
  EXPECT_EQ(body.at("input"), json::array({"red cube", "blue cube", "left arm"}));
  EXPECT_EQ(body.at("encoding_format"), "float");
  EXPECT_EQ(body.at("dimensions"), 3);
}

TEST(OpenAiEmbedderTest, LargeInputsAreSentInBatches) {
  FakeOpenAiServer server;
  const json answer = {{"data",
                        {{{"index", 0}, {"embedding", {1.0, 0.0}}},
                         {{"index", 1}, {"embedding", {0.0, 1.0}}}}}};
  server.Script({{200, answer.dump(), {}, false}});
  OpenAiConfig config = FastConfig(server.base_url());
  config.embedding_batch_size = 2;
  OpenAiEmbedder embedder(config);
  EXPECT_EQ(embedder.Embed({"a", "b", "c", "d"}).vectors.size(), 4u);
  EXPECT_EQ(server.request_count(), 2);
}

TEST(OpenAiEmbedderTest, WrongCountOrDuplicateIndexIsMalformed) {
  FakeOpenAiServer server;
  server.Script({{200, json{{"data", {{{"index", 0}, {"embedding", {1.0}}}}}}.dump(), {}, false},
                 {200,
                  json{{"data",
                        {{{"index", 0}, {"embedding", {1.0}}}, {{"index", 0}, {"embedding", {1.0}}}}}}
                      .dump(),
                  {},
                  false}});
  OpenAiEmbedder embedder(FastConfig(server.base_url()));
  EXPECT_EQ(ExpectLlmError([&] { embedder.Embed({"a", "b"}); }).kind(),
            LlmErrorKind::kMalformedResponse);
  EXPECT_EQ(ExpectLlmError([&] { embedder.Embed({"a", "b"}); }).kind(),
            LlmErrorKind::kMalformedResponse);
}

TEST(RetryHelpersTest, RetryAfterParsesSecondsAndHttpDates) {
  EXPECT_DOUBLE_EQ(detail::ParseRetryAfter("1").value(), 1.0);
  EXPECT_DOUBLE_EQ(detail::ParseRetryAfter(" 2.5 ").value(), 2.5);
  EXPECT_FALSE(detail::ParseRetryAfter("soon").has_value());
  EXPECT_FALSE(detail::ParseRetryAfter("-3").has_value());
  EXPECT_DOUBLE_EQ(detail::ParseRetryAfter("Wed, 21 Oct 2015 07:28:00 GMT").value(), 0.0);  // past
}

TEST(RetryHelpersTest, ServerMessagesAreFoundInTheUsualShapes) {
  EXPECT_EQ(detail::ServerErrorMessage(R"({"error":{"message":"m1"}})"), "m1");
  EXPECT_EQ(detail::ServerErrorMessage(R"({"error":"m2"})"), "m2");
  EXPECT_EQ(detail::ServerErrorMessage(R"({"object":"error","message":"m3"})"), "m3");
  EXPECT_EQ(detail::ServerErrorMessage(R"({"detail":"m4"})"), "m4");
  EXPECT_EQ(detail::ServerErrorMessage("<html>Bad Gateway</html>"), "<html>Bad Gateway</html>");
  EXPECT_EQ(detail::ServerErrorMessage(""), "(empty body)");
  // Anything a server sends becomes text fit for a JSON record: bounded and UTF-8.
  EXPECT_EQ(detail::ServerErrorMessage("<html>\xff\x01</html>"), "<html>\xEF\xBF\xBD\x01</html>");
  const std::string long_message = detail::ServerErrorMessage(std::string(100000, 'x'));
  EXPECT_LT(long_message.size(), 260u);
  EXPECT_NE(long_message.find("(100000 characters)"), std::string::npos) << long_message;
}

}  // namespace
}  // namespace kecra::llm

namespace kecra::llm {
namespace {

// A server that echoes the key into its answer: the answer comes back with *** in its place.
TEST(OpenAiChatModelTest, TheKeyIsScrubbedFromAnswers) {
  testing::FakeOpenAiServer server;
  server.Script({{200, testing::ChatAnswerBody(std::string("{\"tasks\": [], \"note\": \"your key is ") + kTestKey + "\"}", "stop", 5, 5), {}, false}});
  OpenAiChatModel model(FastConfig(server.base_url()));
  ChatRequest request;
  request.model = "gpt-4o";
  request.messages = {{Role::kUser, "hello"}};
  const ChatResponse response = model.Complete(request);
  EXPECT_EQ(response.text.find(kTestKey), std::string::npos) << response.text;
  EXPECT_NE(response.text.find("your key is ***"), std::string::npos) << response.text;
}

// An answer over the size limit is not read: a malformed response naming the limit.
TEST(OpenAiChatModelTest, AnAnswerOverTheSizeLimitIsRefused) {
  testing::FakeOpenAiServer server;
  server.Script({{200, testing::ChatAnswerBody(std::string(detail::kMaxResponseBytes + 10, 'x'), "stop", 5, 5), {}, false}});
  OpenAiConfig config = FastConfig(server.base_url());
  config.total_timeout = std::chrono::seconds(30);  // 16 MiB over loopback
  OpenAiChatModel model(config);
  ChatRequest request;
  request.model = "gpt-4o";
  request.messages = {{Role::kUser, "hello"}};
  try {
    model.Complete(request);
    FAIL() << "a 16 MiB answer was read";
  } catch (const LlmError& e) {
    EXPECT_EQ(e.kind(), LlmErrorKind::kMalformedResponse);
    EXPECT_NE(std::string(e.what()).find("more than 16777216 bytes"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kecra::llm
