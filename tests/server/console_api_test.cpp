// The console's JSON API over real HTTP (an in-process HttpServer on a free loopback port, the
// reference planner, real physics): bad requests get the right status and a message naming what
// was wrong, and leave the checkpoint database as it was; a whole thread runs through answer,
// busy refusal and rewind.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "kecra/core/error.hpp"
#include "kecra/harness/cell.hpp"
#include "kecra/harness/chat_backend.hpp"
#include "kecra/memory/episode_memory.hpp"
#include "kecra/scenario/scenario.hpp"
#include "kecra/server/console.hpp"
#include "kecra/server/http_server.hpp"
// After Eigen (through the headers above): see src/server/http_server.cpp.
#include <httplib.h>

namespace kecra::server {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path FreshTempDir() {
  std::random_device device;
  const fs::path dir = fs::temp_directory_path() / ("kecra_console_api_" + std::to_string(device()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The rows of the checkpoint file and its integrity, read with SQLite directly.
struct DatabaseFacts {
  std::int64_t checkpoints = -1;
  std::int64_t threads = -1;
  std::int64_t metadata = -1;  // rows of thread metadata
  std::string integrity;
};

DatabaseFacts FactsOf(const fs::path& file) {
  DatabaseFacts facts;
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) return facts;
  const auto scalar = [db](const char* sql) {
    sqlite3_stmt* statement = nullptr;
    std::string value;
    if (sqlite3_prepare_v2(db, sql, -1, &statement, nullptr) == SQLITE_OK && sqlite3_step(statement) == SQLITE_ROW) {
      value = reinterpret_cast<const char*>(sqlite3_column_text(statement, 0));
    }
    sqlite3_finalize(statement);
    return value;
  };
  facts.checkpoints = std::stoll(scalar("SELECT count(*) FROM graph_checkpoints"));
  facts.threads = std::stoll(scalar("SELECT count(DISTINCT thread_id) FROM graph_checkpoints"));
  facts.metadata = std::stoll(scalar("SELECT count(*) FROM graph_threads"));
  facts.integrity = scalar("PRAGMA integrity_check");
  sqlite3_close(db);
  return facts;
}

class ConsoleApiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = FreshTempDir();
    scenario::LoadedScenario loaded = scenario::LoadScenarioWithModel(scenario::FindScenario("default"));
    bench_ = std::make_unique<harness::Workbench>(std::move(loaded.model), harness::ChatBackend::Open({}), dir_ / "cp.db");
    memory_ = memory::OpenMemory({}, bench_->chat().embedder());
    ConsoleOptions options;
    options.cell.memory = memory_.get();
    options.image_dir = dir_ / "images";
    console_ = std::make_unique<Console>(*bench_, options);
    ServeOptions serve;
    serve.port = 0;
    http_ = std::make_unique<HttpServer>(*console_, nullptr, serve);
    serving_ = std::thread([this] { http_->Run(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", http_->port());
    client_->set_read_timeout(60, 0);
  }

  void TearDown() override {
    http_->Stop();
    serving_.join();
    http_.reset();
    console_.reset();
    fs::remove_all(dir_);
  }

  // POST `body` as JSON; returns the status and the parsed answer.
  std::pair<int, json> Post(const std::string& path, const std::string& body, const httplib::Headers& headers = {}) {
    const auto res = client_->Post(path.c_str(), headers, body, "application/json");
    if (!res) return {-1, json()};
    return {res->status, json::parse(res->body, nullptr, false)};
  }
  std::pair<int, json> Get(const std::string& path) {
    const auto res = client_->Get(path.c_str());
    if (!res) return {-1, json()};
    return {res->status, json::parse(res->body, nullptr, false)};
  }

  // Starts a thread on the default scenario and returns its id (asserting it waits at the tasks).
  std::string StartThread() {
    const auto [status, thread] = Post("/api/threads", R"({"instruction": "put the red cube on top of the blue cube"})");
    EXPECT_EQ(status, 201) << thread.dump();
    EXPECT_EQ(thread.value("status", ""), "awaiting_tasks") << thread.dump();
    return thread.value("id", "");
  }

  // Polls the thread until it is not busy (at most `seconds`); returns its last view.
  json WaitIdle(const std::string& id, double seconds = 120) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    json view;
    while (std::chrono::steady_clock::now() < deadline) {
      view = Get("/api/threads/" + id).second;
      if (view.is_object() && !view.value("busy", true)) return view;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ADD_FAILURE() << "thread " << id << " still busy after " << seconds << " s: " << view.dump();
    return view;
  }

  static void ExpectError(const std::pair<int, json>& answer, int status, const std::string& part) {
    EXPECT_EQ(answer.first, status) << answer.second.dump();
    ASSERT_TRUE(answer.second.is_object() && answer.second.contains("error")) << answer.second.dump();
    EXPECT_NE(answer.second["error"].get<std::string>().find(part), std::string::npos)
        << "'" << part << "' not in: " << answer.second["error"];
  }

  fs::path dir_;
  std::unique_ptr<harness::Workbench> bench_;
  std::unique_ptr<memory::EpisodeMemory> memory_;
  std::unique_ptr<Console> console_;
  std::unique_ptr<HttpServer> http_;
  std::thread serving_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(ConsoleApiTest, BadStartRequestsAreRefusedAndStoreNothing) {
  ExpectError(Post("/api/threads", "{\"instruction\": \"put the red"), 400, "not valid JSON");
  ExpectError(Post("/api/threads", "[1, 2]"), 400, "must be a JSON object");
  ExpectError(Post("/api/threads", "{}"), 400, "'instruction' is missing");
  ExpectError(Post("/api/threads", R"({"instruction": "   "})"), 400, "'instruction' is empty");
  ExpectError(Post("/api/threads", R"({"instruction": 7})"), 400, "must be a string");
  ExpectError(Post("/api/threads", R"({"instruction": "x", "colour": "red"})"), 400, "unknown field 'colour'");
  ExpectError(Post("/api/threads", R"({"instruction": "put the red cube down", "scenario": "../etc/passwd"})"), 400,
              "unknown scenario '../etc/passwd'");
  ExpectError(Post("/api/threads", R"({"instruction": "put the red cube down", "mode": "fast"})"), 400, "unknown mode 'fast'");
  ExpectError(Post("/api/threads", R"({"instruction": "put the red cube down", "seed": -3})"), 400, "'seed'");
  ExpectError(Post("/api/threads", json{{"instruction", std::string(kMaxInstructionBytes + 1, 'a')}}.dump()), 400,
              std::to_string(kMaxInstructionBytes + 1) + " bytes");
  ExpectError(Post("/api/threads", R"({"instruction": "stack the teapot on the lamp"})"), 400, "teapot");
  EXPECT_EQ(Get("/api/threads").second["threads"].size(), 0u);
  EXPECT_EQ(FactsOf(dir_ / "cp.db").checkpoints, 0);
  EXPECT_EQ(FactsOf(dir_ / "cp.db").metadata, 0);  // the refused start left nothing behind
}

TEST_F(ConsoleApiTest, StartsAtTheSameMomentGetThreadsOfTheirOwn) {
  std::pair<int, json> first, second;
  std::thread other([&] {
    httplib::Client client("127.0.0.1", http_->port());
    client.set_read_timeout(60, 0);
    const auto res = client.Post("/api/threads", R"({"instruction": "put the green cube on top of the purple cube"})",
                                 "application/json");
    if (res) second = {res->status, json::parse(res->body, nullptr, false)};
  });
  first = Post("/api/threads", R"({"instruction": "put the red cube on top of the blue cube"})");
  other.join();
  ASSERT_EQ(first.first, 201) << first.second.dump();
  ASSERT_EQ(second.first, 201) << second.second.dump();
  EXPECT_NE(first.second["id"], second.second["id"]);
  EXPECT_NE(first.second["instruction"], second.second["instruction"]);
  EXPECT_EQ(Get("/api/threads").second["threads"].size(), 2u);
  EXPECT_EQ(FactsOf(dir_ / "cp.db").metadata, 2);
}

TEST_F(ConsoleApiTest, UnknownThreadsAndCheckpointsAre404) {
  ExpectError(Get("/api/threads/no-such-thread"), 404, "thread 'no-such-thread' does not exist");
  ExpectError(Post("/api/threads/no-such-thread/answer", R"({"approve": true})"), 404, "'no-such-thread'");
  ExpectError(Post("/api/threads/no-such-thread/rewind", R"({"checkpoint_id": 1, "approve": true})"), 404, "'no-such-thread'");
  ExpectError(Get("/api/threads/no-such-thread/image/1"), 404, "'no-such-thread'");
  ExpectError(Get("/api/threads/no-such-thread/events"), 404, "'no-such-thread'");
  const std::string id = StartThread();
  ExpectError(Get("/api/threads/" + id + "/checkpoints/99999"), 404, "checkpoint 99999 does not exist");
  ExpectError(Get("/api/threads/" + id + "/image/99999"), 404, "checkpoint 99999 does not exist");
  ExpectError(Get("/api/threads/" + id + "/image/x1"), 400, "must be a number, not 'x1'");
  ExpectError(Get("/api/nothing-here"), 404, "no route GET /api/nothing-here");
}

TEST_F(ConsoleApiTest, AWholeThreadWithABusyRefusalAndRewinds) {
  const std::string id = StartThread();
  const json started = Get("/api/threads/" + id).second;
  ASSERT_EQ(started["review"]["kind"], "tasks");
  EXPECT_FALSE(started["review"]["tasks"].empty());
  const std::int64_t first_review = started["review"]["checkpoint_id"];

  ExpectError(Post("/api/threads/" + id + "/answer", R"({"approve": false})"), 400, "'approve' must be true");
  ExpectError(Post("/api/threads/" + id + "/answer", R"({"approve": true, "correction": "no"})"), 400, "not both");
  ExpectError(Post("/api/threads/" + id + "/answer", "{}"), 400, "needs 'approve'");
  ExpectError(Post("/api/threads/" + id + "/continue", "{}"), 409, "nothing to continue");

  // Approve: the poses are generated and executed on the agent worker; a second approve while
  // that runs is refused, never queued.
  const auto accepted = Post("/api/threads/" + id + "/answer", R"({"approve": true})");
  ASSERT_EQ(accepted.first, 202) << accepted.second.dump();
  EXPECT_TRUE(accepted.second["thread"]["busy"].get<bool>());
  ExpectError(Post("/api/threads/" + id + "/answer", R"({"approve": true})"), 409, "is busy");
  ExpectError(Post("/api/threads/" + id + "/rewind", json{{"checkpoint_id", first_review}, {"approve", true}}.dump()), 409, "is busy");
  const json executed = WaitIdle(id);
  ASSERT_EQ(executed["status"], "awaiting_poses") << executed.dump();
  EXPECT_EQ(executed["review"]["kind"], "poses");
  EXPECT_EQ(executed["review"]["execution"]["status"], "completed");
  EXPECT_NE(executed["review"]["environment"].get<std::string>().find("red cube"), std::string::npos);  // re-perceived
  EXPECT_EQ(executed["steps"], 3);
  const DatabaseFacts before = FactsOf(dir_ / "cp.db");

  // Rewinds that cannot be: each refused with its reason; nothing is written.
  ExpectError(Post("/api/threads/" + id + "/rewind", R"({"checkpoint_id": 99999, "approve": true})"), 404,
              "checkpoint 99999 does not exist");
  ExpectError(Post("/api/threads/" + id + "/rewind", R"({"checkpoint_id": "3"})"), 400, "positive integer");
  ExpectError(Post("/api/threads/" + id + "/rewind", json{{"checkpoint_id", first_review}}.dump()), 400,
              "waits at confirm_tasks");
  ExpectError(Post("/api/threads/" + id + "/rewind", json{{"checkpoint_id", 1}, {"approve", true}}.dump()), 400,
              "did not wait for an answer");
  const std::string other = StartThread();
  const std::int64_t other_checkpoint = Get("/api/threads/" + other).second["checkpoint_id"];
  ExpectError(Post("/api/threads/" + id + "/rewind", json{{"checkpoint_id", other_checkpoint}, {"approve", true}}.dump()),
              404, "belongs to thread '" + other + "'");
  const DatabaseFacts after = FactsOf(dir_ / "cp.db");
  EXPECT_EQ(after.checkpoints, before.checkpoints + 3);  // the other thread's start, nothing else
  EXPECT_EQ(after.integrity, "ok");

  // Approve the execution: the episode ends and its goal is judged on the physics state.
  ASSERT_EQ(Post("/api/threads/" + id + "/answer", R"({"approve": true})").first, 202);
  const json ended = WaitIdle(id);
  ASSERT_EQ(ended["status"], "ended") << ended.dump();
  EXPECT_EQ(ended["steps"], 4);
  EXPECT_TRUE(ended["outcome"]["goal"]["holds"].get<bool>()) << ended["outcome"].dump();
  const std::int64_t end_checkpoint = ended["checkpoint_id"];
  ExpectError(Post("/api/threads/" + id + "/answer", R"({"approve": true})"), 409, "not waiting for an answer");
  ExpectError(Post("/api/threads/" + id + "/rewind", json{{"checkpoint_id", end_checkpoint}}.dump()), 409, "ended its branch");

  // Rewind to the first task review with a correction: a new branch; the old one stays.
  ASSERT_EQ(Post("/api/threads/" + id + "/rewind",
                 json{{"checkpoint_id", first_review}, {"correction", "use the left arm for the red cube"}}.dump())
                .first,
            202);
  const json branched = WaitIdle(id);
  EXPECT_EQ(branched["status"], "awaiting_tasks") << branched.dump();
  int on_branch = 0, with_correction = 0;
  for (const json& row : branched["history"]) {
    on_branch += row["on_branch"].get<bool>() ? 1 : 0;
    with_correction += row["answer"] == "use the left arm for the red cube" ? 1 : 0;
  }
  EXPECT_EQ(with_correction, 1);
  EXPECT_LT(on_branch, static_cast<int>(branched["history"].size()));  // the first branch is still listed
  const json ended_checkpoint = Get("/api/threads/" + id + "/checkpoints/" + std::to_string(end_checkpoint)).second;
  EXPECT_EQ(ended_checkpoint["status"], "ended");
  EXPECT_FALSE(ended_checkpoint["on_branch"].get<bool>());
  EXPECT_EQ(FactsOf(dir_ / "cp.db").integrity, "ok");
}

TEST_F(ConsoleApiTest, OversizeBodiesWrongTypesAndOtherOriginsAreRefused) {
  const std::string id = StartThread();
  const DatabaseFacts before = FactsOf(dir_ / "cp.db");
  const std::string huge = json{{"correction", std::string(70 * 1024, 'x')}}.dump();
  ExpectError(Post("/api/threads/" + id + "/answer", huge), 413, "larger than 65536 bytes");
  const std::string long_correction = json{{"correction", std::string(kMaxCorrectionBytes + 1, 'x')}}.dump();
  ExpectError(Post("/api/threads/" + id + "/answer", long_correction), 400, "at most " + std::to_string(kMaxCorrectionBytes));
  const auto text = client_->Post(("/api/threads/" + id + "/answer").c_str(), R"({"approve": true})", "text/plain");
  ASSERT_TRUE(text);
  EXPECT_EQ(text->status, 415);
  EXPECT_NE(text->body.find("Content-Type: application/json"), std::string::npos) << text->body;
  ExpectError(Post("/api/threads/" + id + "/answer", R"({"approve": true})", {{"Origin", "http://evil.example"}}), 403,
              "http://evil.example");
  const std::string own = "http://127.0.0.1:" + std::to_string(http_->port());
  EXPECT_EQ(Post("/api/threads/" + id + "/answer", R"({"correction": "use the left arm"})", {{"Origin", own}}).first, 202);
  WaitIdle(id);
  const DatabaseFacts after = FactsOf(dir_ / "cp.db");
  EXPECT_GT(after.checkpoints, before.checkpoints);  // only the accepted answer wrote
  EXPECT_EQ(after.threads, 1);
  EXPECT_EQ(after.integrity, "ok");
}

TEST_F(ConsoleApiTest, NoPathReachesTheFileSystem) {
  const std::string id = StartThread();
  for (const std::string& path : std::vector<std::string>{"/assets/../../../../etc/passwd", "/assets/%2e%2e/%2e%2e/CMakeLists.txt", "/../CMakeLists.txt",
        "/assets/console.js/../../../CMakeLists.txt", "/assets/..%2f..%2fCMakeLists.txt", "/assets/index.html",
        "/web/index.html", "/api/threads/" + id + "/image/..%2f..%2fcp.db", "/etc/passwd", "/assets/consoleXjs"}) {
    const auto res = client_->Get(path.c_str());
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 404) << path << ": " << res->body.substr(0, 200);
    EXPECT_EQ(res->body.find("root:"), std::string::npos) << path;
    EXPECT_EQ(res->body.find("cmake_minimum_required"), std::string::npos) << path;
    EXPECT_NE(res->body.find("\"error\""), std::string::npos) << path;
  }
  const auto page = client_->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<html"), std::string::npos);
  const auto image = client_->Get(("/api/threads/" + id + "/image/" + std::to_string(Get("/api/threads/" + id).second["checkpoint_id"].get<std::int64_t>())).c_str());
  ASSERT_TRUE(image);
  EXPECT_EQ(image->status, 200);
  EXPECT_EQ(image->get_header_value("Content-Type"), "image/png");
  EXPECT_EQ(image->body.substr(1, 3), "PNG");
}

TEST_F(ConsoleApiTest, ANonLocalBindNeedsATokenAndEveryRequestCarriesIt) {
  ServeOptions open;
  open.bind = "0.0.0.0";
  open.port = 0;
  try {
    HttpServer refused(*console_, nullptr, open);
    ADD_FAILURE() << "a non-local bind without a token was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0.0.0.0 (not loopback) needs a token"), std::string::npos) << e.what();
  }
  open.token = NewToken();
  ASSERT_EQ(open.token.size(), 32u);
  HttpServer guarded(*console_, nullptr, open);
  std::thread serving([&] { guarded.Run(); });
  httplib::Client client("127.0.0.1", guarded.port());
  const auto bare = client.Get("/api/threads");
  ASSERT_TRUE(bare);
  EXPECT_EQ(bare->status, 401);
  EXPECT_NE(bare->body.find("needs its token"), std::string::npos) << bare->body;
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 401);
  const auto wrong = client.Get("/api/threads", {{"Authorization", "Bearer " + std::string(32, '0')}});
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 401);
  EXPECT_NE(wrong->body.find("not this server's"), std::string::npos);
  const auto post = client.Post("/api/threads", R"({"instruction": "put the red cube on the blue cube"})", "application/json");
  ASSERT_TRUE(post);
  EXPECT_EQ(post->status, 401);
  EXPECT_EQ(FactsOf(dir_ / "cp.db").checkpoints, 0);
  const auto health = client.Get("/api/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  const auto bearer = client.Get("/api/threads", {{"Authorization", "Bearer " + open.token}});
  ASSERT_TRUE(bearer);
  EXPECT_EQ(bearer->status, 200);
  const auto header = client.Get("/api/info", {{"X-Kecra-Token", open.token}});
  ASSERT_TRUE(header);
  EXPECT_EQ(header->status, 200);
  const auto login = client.Get(("/?token=" + open.token).c_str());  // sets the cookie, then back to /
  ASSERT_TRUE(login);
  EXPECT_EQ(login->status, 302);
  EXPECT_NE(login->get_header_value("Set-Cookie").find("kecra_token=" + open.token), std::string::npos);
  const auto cookie = client.Get("/", {{"Cookie", "theme=dark; kecra_token=" + open.token}});
  ASSERT_TRUE(cookie);
  EXPECT_EQ(cookie->status, 200);
  guarded.Stop();
  serving.join();
}

TEST_F(ConsoleApiTest, TheEventStreamSendsTheThreadThenItsCheckpoints) {
  const std::string id = StartThread();
  const std::int64_t waiting = Get("/api/threads/" + id).second["checkpoint_id"];
  std::string events;
  std::thread reader([&] {
    httplib::Client stream("127.0.0.1", http_->port());
    stream.set_read_timeout(60, 0);
    stream.Get(("/api/threads/" + id + "/events").c_str(), [&](const char* data, std::size_t size) {
      events.append(data, size);
      return events.find("\"status\":\"awaiting_poses\"") == std::string::npos;  // stop once executed
    });
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(Post("/api/threads/" + id + "/answer", R"({"approve": true})").first, 202);
  reader.join();
  EXPECT_EQ(events.rfind("event: thread\n", 0), 0u) << events.substr(0, 200);
  EXPECT_NE(events.find("event: checkpoint\ndata: {\"checkpoint_id\":" + std::to_string(waiting + 1)), std::string::npos) << events;
  EXPECT_NE(events.find("\"node\":\"execute\""), std::string::npos) << events;
  EXPECT_NE(events.find("\"status\":\"running\""), std::string::npos) << events;
}

}  // namespace
}  // namespace kecra::server
