// `kecra serve` killed mid-execution (SIGKILL) and started again on the same files: the thread
// reopens at its last checkpoint, runs on when asked to continue, and ends where an
// uninterrupted thread does; SIGTERM stops the server cleanly.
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
  Server(const fs::path& dir, const std::string& log_name) : log_(dir / log_name) {
    pid_ = fork();
    if (pid_ == 0) {
      const std::string out = log_.string();
      freopen(out.c_str(), "w", stdout);
      dup2(fileno(stdout), STDERR_FILENO);
      const std::string checkpoints = (dir / "cp.db").string(), kg = (dir / "kg.db").string(),
                        images = (dir / "images").string();
      execl(KECRA_BINARY, KECRA_BINARY, "serve", "default", "--port", "0", "--checkpoints", checkpoints.c_str(), "--kg",
            kg.c_str(), "--images", images.c_str(), static_cast<char*>(nullptr));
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

 private:
  fs::path log_;
  pid_t pid_ = -1;
  int port_ = 0;
  std::unique_ptr<httplib::Client> client_;
};

const char* kInstruction = R"({"instruction": "put the red cube on top of the blue cube"})";

bool Idle(const json& view) { return !view.value("busy", true); }

TEST(ConsoleRestartTest, KilledMidExecutionTheThreadReopensAtItsLastCheckpointAndContinues) {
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

}  // namespace
