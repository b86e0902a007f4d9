// `kecra serve` as a process. Killed mid-execution (SIGKILL) and started again on the same files:
// the thread reopens at its last checkpoint, runs on when asked to continue, and ends where an
// uninterrupted thread does; SIGTERM stops the server cleanly. With `--llm openai` against an
// OpenAI-compatible server on loopback (the fault server without faults), a thread runs the same.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <httplib.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

fs::path FreshTempDir() {
  std::random_device device;
  const fs::path dir = fs::temp_directory_path() / ("kecra_console_restart_" + std::to_string(device()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A `kecra serve` process on a free port over the files in `dir`.
class Server {
 public:
  Server(const fs::path& dir, const std::string& log_name, std::vector<std::string> extra = {}) : log_(dir / log_name) {
    std::vector<std::string> words = {KECRA_BINARY, "serve", "default", "--port", "0",
                                      "--checkpoints", (dir / "cp.db").string(), "--kg", (dir / "kg.db").string(),
                                      "--images", (dir / "images").string()};
    words.insert(words.end(), extra.begin(), extra.end());
    pid_ = fork();
    if (pid_ == 0) {
      if (!freopen(log_.c_str(), "w", stdout)) _exit(126);
      dup2(fileno(stdout), STDERR_FILENO);
      std::vector<char*> argv;
      for (std::string& word : words) argv.push_back(word.data());
      argv.push_back(nullptr);
      execv(KECRA_BINARY, argv.data());
      _exit(127);
    }
    const std::regex listening(R"(listening on http://127\.0\.0\.1:(\d+)/)");
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    std::smatch match;
    std::string text;
    while (Clock::now() < deadline && !std::regex_search(text = ReadFile(log_), match, listening)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (match.empty()) {
      ADD_FAILURE() << "kecra serve did not say where it listens: " << text;
      return;
    }
    port_ = std::stoi(match[1]);
    client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
    client_->set_read_timeout(60, 0);
  }
  ~Server() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  json Get(const std::string& path) {
    if (!client_) return json();
    const auto res = client_->Get(path.c_str());
    return res ? json::parse(res->body, nullptr, false) : json();
  }
  int Post(const std::string& path, const std::string& body, json* answer = nullptr) {
    if (!client_) return -1;
    const auto res = client_->Post(path.c_str(), body, "application/json");
    if (res && answer) *answer = json::parse(res->body, nullptr, false);
    return res ? res->status : -1;
  }
  // Polls the thread until `done` holds for its view (at most 120 s); returns the view.
  template <typename Done>
  json WaitFor(const std::string& id, Done done, int poll_ms = 100) {
    const auto deadline = Clock::now() + std::chrono::seconds(120);
    json view;
    while (Clock::now() < deadline) {
      view = Get("/api/threads/" + id);
      if (view.is_object() && done(view)) return view;
      std::this_thread::sleep_for(std::chrono::milliseconds(poll_ms));
    }
    ADD_FAILURE() << "thread " << id << " never reached the awaited state: " << view.dump().substr(0, 2000);
    return view;
  }
  // Sends `signal` and returns the exit status (or -1 when it did not exit within 60 s).
  int Stop(int signal) {
    kill(pid_, signal);
    for (int i = 0; i < 600; ++i) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return -1;
  }
  std::string Log() const { return ReadFile(log_); }
  int port() const { return port_; }

 private:
  fs::path log_;
  pid_t pid_ = -1;
  int port_ = 0;
  std::unique_ptr<httplib::Client> client_;
};

const char* kInstruction = R"({"instruction": "put the red cube on top of the blue cube"})";

bool Idle(const json& view) { return !view.value("busy", true); }

TEST(ConsoleProcessTest, KilledMidExecutionTheThreadReopensAtItsLastCheckpointAndContinues) {
  const fs::path dir = FreshTempDir();
  std::string id;
  json last_row;
  {
    Server first(dir, "first.log");
    json started;
    ASSERT_EQ(first.Post("/api/threads", kInstruction, &started), 201) << first.Log();
    id = started["id"];
    ASSERT_EQ(first.Post("/api/threads/" + id + "/answer", R"({"approve": true})"), 202);
    // Wait until the arms move (the execute step runs), then kill the server without warning.
    const json executing = first.WaitFor(
        id, [](const json& view) { return view["activity"].get<std::string>().find("executing") != std::string::npos; }, 10);
    ASSERT_TRUE(executing["busy"].get<bool>()) << executing.dump().substr(0, 500);
    EXPECT_EQ(first.Stop(SIGKILL), 128 + SIGKILL);
  }
  Server second(dir, "second.log");
  const json reopened = second.Get("/api/threads/" + id);
  ASSERT_TRUE(reopened.is_object()) << second.Log();
  EXPECT_EQ(reopened["status"], "stopped") << reopened.dump().substr(0, 500);
  EXPECT_FALSE(reopened["busy"].get<bool>());
  const json& history = reopened["history"];
  ASSERT_FALSE(history.empty());
  EXPECT_EQ(reopened["checkpoint_id"], history.back()["checkpoint_id"]);
  EXPECT_EQ(history.back()["node"], "execute");  // the step that was running when it died runs next
  EXPECT_EQ(history.back()["status"], "pending");
  EXPECT_EQ(second.Post("/api/threads/" + id + "/answer", R"({"approve": true})"), 409);  // nothing waits

  ASSERT_EQ(second.Post("/api/threads/" + id + "/continue", "{}"), 202);
  const json continued = second.WaitFor(id, Idle);
  ASSERT_EQ(continued["status"], "awaiting_poses") << continued.dump().substr(0, 1000);
  EXPECT_EQ(continued["review"]["execution"]["status"], "completed");
  EXPECT_EQ(continued["history"].size(), history.size() + 2);  // execute, then the confirm_poses pause

  // An uninterrupted thread of the same instruction executes the same poses.
  json fresh;
  ASSERT_EQ(second.Post("/api/threads", kInstruction, &fresh), 201);
  ASSERT_EQ(second.Post("/api/threads/" + fresh["id"].get<std::string>() + "/answer", R"({"approve": true})"), 202);
  const json uninterrupted = second.WaitFor(fresh["id"], Idle);
  ASSERT_EQ(uninterrupted["status"], "awaiting_poses");
  EXPECT_EQ(continued["review"]["poses"], uninterrupted["review"]["poses"]);
  EXPECT_EQ(continued["review"]["tasks"], uninterrupted["review"]["tasks"]);

  ASSERT_EQ(second.Post("/api/threads/" + id + "/answer", R"({"approve": true})"), 202);
  const json ended = second.WaitFor(id, Idle);
  EXPECT_EQ(ended["status"], "ended");
  EXPECT_TRUE(ended["outcome"]["goal"]["holds"].get<bool>()) << ended["outcome"].dump();
  EXPECT_EQ(second.Stop(SIGTERM), 0) << second.Log();
  EXPECT_NE(second.Log().find("kecra serve: stopped"), std::string::npos) << second.Log();
  fs::remove_all(dir);
}

// `kecra serve ARGUMENTS` run to its end (it must refuse, not serve: exit 124 after 60 s if it
// serves): exit status and output.
std::pair<int, std::string> ServeOnce(const std::string& arguments) {
  const std::string command = "timeout 60 " + std::string(KECRA_BINARY) + " serve " + arguments + " 2>&1 </dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  for (std::size_t n; pipe && (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  const int raw = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, output};
}

TEST(ConsoleProcessTest, BadOptionsAreExitStatus2WithTheReason) {
  const fs::path dir = FreshTempDir();
  const std::string files = " --checkpoints " + (dir / "cp.db").string() + " --kg " + (dir / "kg.db").string();
  const auto expect_refused = [](const std::pair<int, std::string>& run, const std::string& part) {
    EXPECT_EQ(run.first, 2) << run.second;
    EXPECT_NE(run.second.find(part), std::string::npos) << "'" << part << "' not in: " << run.second;
  };
  expect_refused(ServeOnce("--port 70000" + files), "--port 70000 is outside 0-65535");
  expect_refused(ServeOnce("no_such_scenario --port 0" + files), "no_such_scenario");
  expect_refused(ServeOnce("--port 0 --results " + (dir / "missing.db").string() + files), "missing.db");
  expect_refused(ServeOnce("--port 0 --bind 203.0.113.9" + files), "203.0.113.9");  // not this machine's
  {
    Server running(dir, "running.log");  // holds a port: a second server must not share it
    ASSERT_GT(running.port(), 0);
    const std::string port = std::to_string(running.port());
    expect_refused(ServeOnce("--port " + port + " --checkpoints " + (dir / "other.db").string() + " --kg " +
                             (dir / "kg2.db").string()),
                   "cannot listen on 127.0.0.1:" + port);
  }
  EXPECT_FALSE(fs::exists(dir / "missing.db"));  // a results database is only read
  fs::remove_all(dir);
}

TEST(ConsoleProcessTest, AThreadRunsWithAnOpenAiCompatibleServer) {
  const fs::path dir = FreshTempDir();
  const fs::path port_file = dir / "llm.port", requests = dir / "llm.jsonl";
  const pid_t llm = fork();
  if (llm == 0) {
    execl(KECRA_FAULT_SERVER, KECRA_FAULT_SERVER, "--port", "0", "--port-file", port_file.c_str(), "--log",
          requests.c_str(), "--fault-rate", "0", "--outage-rate", "0", static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 200 && !fs::exists(port_file); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  int llm_port = 0;
  std::ifstream(port_file) >> llm_port;
  ASSERT_GT(llm_port, 0);
  {
    Server server(dir, "serve.log", {"--llm", "openai", "--model", "local-model", "--base-url",
                                     "http://127.0.0.1:" + std::to_string(llm_port) + "/v1"});
    const json info = server.Get("/api/info");
    EXPECT_NE(info.value("model", "").find("127.0.0.1:" + std::to_string(llm_port)), std::string::npos) << info.dump();
    json started;
    ASSERT_EQ(server.Post("/api/threads", kInstruction, &started), 201) << server.Log();
    EXPECT_EQ(started["status"], "awaiting_tasks");
    const std::string id = started["id"];
    ASSERT_EQ(server.Post("/api/threads/" + id + "/answer", R"({"approve": true})"), 202);
    const json executed = server.WaitFor(id, Idle);
    EXPECT_EQ(executed["status"], "awaiting_poses") << executed.dump().substr(0, 1000);
    EXPECT_EQ(executed["state"]["llm_calls"], 2);
  }
  // The two calls (plan tasks, generate poses) went to the server; embeddings for memory too.
  std::istringstream lines(ReadFile(requests));
  int chats = 0;
  for (std::string line; std::getline(lines, line);) {
    chats += json::parse(line).value("path", "").find("chat/completions") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(chats, 2) << ReadFile(requests).substr(0, 1000);
  kill(llm, SIGTERM);
  waitpid(llm, nullptr, 0);
  fs::remove_all(dir);
}

}  // namespace
